<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS (2.9) transports and discovery for hexswarm. Endpoint QoS is NOT
  here: it comes from hexswarm_qos.yaml. Loaded by the adapter with
  load_XML_profiles_file (DdsEndpointConfig::vendor_files).

  hexswarm_participant: one machine over loopback. UDPv4 only (no shared
  memory, so Fast DDS and Cyclone DDS share a transport), bound to 127.0.0.1,
  discovery by unicast to the initial peer 127.0.0.1: `lo` has no multicast
  flag, so Cyclone on loopback never hears multicast. maxInitialPeersRange is
  how many participant ids per domain are probed on the peer (agents + world).

  hexswarm_participant_multicast: namespaces, containers, hosts (veth carries
  multicast). UDPv4 only, multicast discovery, no initial peers (a peer list
  replaces the default multicast locators, and Fast DDS -> Cyclone then fails).

  Socket buffers of 4 MiB (the kernel caps them at net.core.rmem_max /
  wmem_max): with the 208 KiB default, 33 processes on loopback overflowed
  receive buffers (RcvbufErrors), and each lost datagram cost a heartbeat
  period of repair.

  Both announce every 0.5 s (the default 3 s delays discovery by up to 3 s).
  Keep element spellings as Fast DDS 2.9 parses them (RELIABLE, not
  RELIABLE_RELIABILITY_QOS): one bad element makes the whole file fail.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>hexswarm_udp_loopback</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
        <maxInitialPeersRange>64</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>hexswarm_udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="hexswarm_participant">
      <rtps>
        <userTransports>
          <transport_id>hexswarm_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>10</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>500000000</nanosec>
            </leaseAnnouncement>
            <initialAnnouncements>
              <count>5</count>
              <period>
                <sec>0</sec>
                <nanosec>100000000</nanosec>
              </period>
            </initialAnnouncements>
          </discovery_config>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <participant profile_name="hexswarm_participant_multicast">
      <rtps>
        <userTransports>
          <transport_id>hexswarm_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration>
              <sec>10</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>500000000</nanosec>
            </leaseAnnouncement>
            <initialAnnouncements>
              <count>5</count>
              <period>
                <sec>0</sec>
                <nanosec>100000000</nanosec>
              </period>
            </initialAnnouncements>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
