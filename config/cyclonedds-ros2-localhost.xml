<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS (0.10) for octotrav-server beside ROS 2 nodes on the same computer, with the
  discovery settings rmw_cyclonedds itself uses when ROS 2 is told to stay on the host
  (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST): loopback, no multicast, unicast discovery of
  localhost, participant indices 0..32. Both sides then probe the same port range, so each
  finds the other at once whichever starts first. Use it as
    CYCLONEDDS_URI=file://$PWD/config/cyclonedds-ros2-localhost.xml octotrav-server --domain $ROS_DOMAIN_ID ...
  At most 33 participants (ROS 2 processes and OctoTrav programs) fit on the host this way;
  docs/ros2.md says what to do beyond that.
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
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="localhost"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
