<?xml version="1.0" encoding="UTF-8"?>
<!--
  Eclipse Cyclone DDS 0.10 configuration for talking to gazecast's Fast DDS programs on this host only.
  The gazecast Cyclone programs (client/cyclone/) load it when CYCLONEDDS_URI is unset; a ROS 2 node on
  rmw_cyclonedds_cpp uses it with CYCLONEDDS_URI=file://$PWD/config/cyclonedds_loopback.xml.

  Loopback only, mirroring config/gazecast_qos.xml (UDPv4 whitelist 127.0.0.1, initial peer 127.0.0.1,
  maxInitialPeersRange 32), and discoverable both ways a local peer may look:
  - NetworkInterface 127.0.0.1: no traffic on any other interface.
  - multicast="true": `lo` has no MULTICAST flag, so Cyclone would not use multicast on it unless told;
    this is what ROS_LOCALHOST_ONLY=1 does in rmw_cyclonedds_cpp, and ROS 2 nodes set up that way find
    each other only by SPDP multicast (239.255.0.1) on `lo`.
  - Unicast discovery as well, which is how Fast DDS's initial peer 127.0.0.1 works and what keeps working
    where multicast on `lo` does not: ParticipantIndex auto gives this participant the well-known port of
    a DDSI participant index (7410 + 250 * domain + 2 * index), and the peer 127.0.0.1 without a port makes
    Cyclone send SPDP to the ports of indices 0..MaxAutoParticipantIndex. Fast DDS sends to indices 0..31
    (maxInitialPeersRange 32), so Cyclone's index must stay below 32.
  Domain id "any": the domain comes from the program (--domain, ROS_DOMAIN_ID).
-->
<CycloneDDS xmlns="https://cdds.io/config"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:schemaLocation="https://cdds.io/config https://raw.githubusercontent.com/eclipse-cyclonedds/cyclonedds/releases/0.10.x/etc/cyclonedds.xsd">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1" multicast="true"/>
      </Interfaces>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
