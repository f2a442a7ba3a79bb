<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS (0.10) transports and discovery for hexswarm, one machine over
  loopback. Endpoint QoS is NOT here (Cyclone's XML has none): it comes from
  hexswarm_qos.yaml. Passed by the adapter to dds_create_domain
  (DdsEndpointConfig::vendor_files, the registry's config_file), for every domain id.

  UDP on 127.0.0.1 only; `lo` has no multicast flag, so discovery is unicast
  to the peer 127.0.0.1, probing participant indices 0..MaxAutoParticipantIndex
  (the same port formula as Fast DDS's participant ids, so the vendors find
  each other). For namespaces, containers or hosts, use the real interface,
  AllowMulticast true and no Peers.

  Internal: socket buffers up to 4 MiB (the 208 KiB default overflowed with
  33 processes on loopback). NackDelay 1 ms (default 100 ms): a reader that
  learns from a heartbeat that it missed a sample (a reader created just
  after the sample was written) asks for it at once instead of 100 ms later;
  it costs nothing measurable at 32 agents and removes most 100 ms step
  stalls (docs/PERFORMANCE.md). The heartbeat interval stays at Cyclone's
  100 ms: 20 ms doubles 8-agent lockstep but slows 32 single-drone
  processes, which are CPU-bound on 2 cores.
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
      <NackDelay>1ms</NackDelay>
    </Internal>
  </Domain>
</CycloneDDS>
