<?xml version="1.0" encoding="UTF-8"?>
<!--
  gazecast QoS for a network with multicast: containers on one bridge network (docker/compose.yaml), hosts on a
  LAN. UDPv4 on every interface, the standard multicast discovery (SPDP on 239.255.0.1), no shared memory: shared
  memory and data-sharing do not cross container boundaries (Fast DDS issues #1755, #5096, #5265: the
  participants match, then no data arrives), so everything goes over UDP even between two programs of one host.
  To keep DDS off other interfaces, add an <interfaceWhiteList> to the transport. Without multicast, use
  gazecast_qos_discovery.xml. docs/deployment.md.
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
          <!-- as on loopback: announce often at first, so that late joiners match within a second -->
          <discovery_config>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
            <initialAnnouncements>
              <count>10</count>
              <period><sec>0</sec><nanosec>50000000</nanosec></period>
            </initialAnnouncements>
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
