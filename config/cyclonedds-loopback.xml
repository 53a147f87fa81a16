<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS (0.10) configuration for running OctoTrav on one machine: loopback only,
  no multicast, unicast discovery of the local host. Use it as
    CYCLONEDDS_URI=file://$PWD/config/cyclonedds-loopback.xml
  Domain id="any": the domain id comes from the program (its domain option), so that parallel
  tests in different domains cannot see each other.
  ParticipantIndex auto: each participant on the host takes the next free index; unicast
  discovery probes indices 0..MaxAutoParticipantIndex on the peer, so the maximum bounds
  how many participants (servers, clients, test processes) may share one host and domain.
-->
<CycloneDDS xmlns="https://cdds.io/config"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:schemaLocation="https://cdds.io/config https://raw.githubusercontent.com/eclipse-cyclonedds/cyclonedds/releases/0.10.x/etc/cyclonedds.xsd">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1" multicast="false"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="localhost"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
