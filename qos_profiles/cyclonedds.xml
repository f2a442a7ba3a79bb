<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS (0.10) transports and discovery for hexswarm, one machine over
  loopback. Endpoint QoS is NOT here (Cyclone's XML has none): it comes from
  hexswarm_qos.yaml. Passed by the adapter to dds_create_domain
  (DdsEndpointConfig::cyclonedds_config_file), for every domain id.

  UDP on 127.0.0.1 only; `lo` has no multicast flag, so discovery is unicast
  to the peer 127.0.0.1, probing participant indices 0..MaxAutoParticipantIndex
  (the same port formula as Fast DDS's participant ids, so the vendors find
  each other). For namespaces, containers or hosts, use the real interface,
  AllowMulticast true and no Peers.

  Internal: socket buffers up to 4 MiB (the 208 KiB default overflowed with
  33 processes on loopback). Heartbeat and NACK delay stay at Cyclone's
  100 ms: 20 ms / 1 ms cut the 8-agent p99 step from 197 to 20 ms but halved
  32-agent throughput (15 -> 8 steps/s, CPU-bound on 2 cores).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <Transport>udp</Transport>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>63</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default" max="4MB"/>
      <SocketSendBufferSize min="default" max="4MB"/>
    </Internal>
  </Domain>
</CycloneDDS>
