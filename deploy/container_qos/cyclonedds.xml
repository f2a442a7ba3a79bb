<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS (0.10) in a container (deploy/compose.yaml): UDP, the interface
  chosen automatically (the container's eth0; lo is never chosen when another
  interface exists), multicast for discovery only (data multicast makes Fast
  DDS 2.9.1 abort, see qos_profiles/discovery/cyclonedds.xml.multicast.in),
  participant index auto so that unicast ports follow 7400 + 250*domain +
  10/11 + 2*index; MaxAutoParticipantIndex bounds the participants of one
  domain in one container (one process per container: 3 domains x 1).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
      <Transport>udp</Transport>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>7</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
