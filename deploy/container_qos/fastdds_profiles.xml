<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS (2.9) transports and discovery in a container (deploy/compose.yaml):
  UDPv4 only - shared memory does not cross containers, and Fast DDS with its
  default transports (SHM + UDP) failed to match across namespaces in 3 of 6
  runs here; every interface of the container (it has one, eth0); multicast
  discovery on the container network (a network with a default route, or a
  224.0.0.0/4 route on an internal one); no initial peers (a peer list
  replaces the multicast locators, and Fast DDS -> Cyclone then fails).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>hexswarm_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="hexswarm_participant">
      <rtps>
        <userTransports>
          <transport_id>hexswarm_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
            <initialAnnouncements>
              <count>5</count>
              <period><sec>0</sec><nanosec>100000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
