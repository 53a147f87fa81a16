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
  HeartbeatInterval 2 ms (Cyclone's default is 100 ms): a reliable writer keeps each sample
  until its readers acknowledge it, and they acknowledge on a heartbeat. With the default, a
  client asking for 10,000 points in a loop left the server's reply writer holding its last 64
  replies (its history depth: about 30 MB of 480 KB replies), each new one in fresh memory,
  and the 10,000-point query took 8 ms over DDS for its first 64 calls (points answered from
  their own columns) against 4-5 ms with prompt acknowledgements. Heartbeats go only while
  something is unacknowledged; towards a reader that does not answer they still back off to
  Cyclone's maximum.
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
    <Internal>
      <HeartbeatInterval min="1ms" minsched="1ms">2ms</HeartbeatInterval>
    </Internal>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="localhost"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
