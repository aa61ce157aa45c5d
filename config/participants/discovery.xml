<?xml version="1.0" encoding="UTF-8"?>
<!--
  gazecast QoS for a network without multicast: every participant is a CLIENT of a Fast DDS Discovery Server,
  `fastdds discovery -i 0` (Debian's fastdds-tools; id 0 is the GUID prefix below, port 11811 the default),
  reached as the host name gazecast-discovery (a compose service, an /etc/hosts line, a DNS name; or write its
  address here). Discovery goes through the server by unicast; samples go straight from writer to reader by
  unicast UDP. No shared memory (see gazecast_qos_udp.xml). docs/deployment.md.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>network_udp</transport_id>
        <type>UDPv4</type>
        <!-- 4 MiB socket buffers: why in gazecast_qos.xml -->
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="gazecast_participant" is_default_profile="true">
      <rtps>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>gazecast-discovery</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <!-- ping the server every 250 ms until it answers (it may start after the client) -->
            <clientAnnouncementPeriod><sec>0</sec><nanosec>250000000</nanosec></clientAnnouncementPeriod>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <userTransports>
          <transport_id>network_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
