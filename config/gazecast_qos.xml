<?xml version="1.0" encoding="UTF-8"?>
<!--
  gazecast QoS profiles for Fast DDS 2.9. Every program loads this file (or the one given by
  FASTRTPS_DEFAULT_PROFILES_FILE, or by its -qos flag) and creates its entities by profile name; no QoS is set in code.
  Topics carry no keys, so one topic's history holds every device's samples: depths are sized for many devices.
  Transport: UDPv4 on the loopback interface only, with 127.0.0.1 as initial peer (edit the whitelist and peers, or
  pass another file, to talk across hosts or containers). Shared memory is left out on purpose: with it, readers that
  joined after a writer missed that writer's volatile samples for seconds (measured with Fast DDS 2.9.1 here).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <!-- 4 MiB socket buffers (the kernel caps them at net.core.[rw]mem_max): at the default 208 KiB a burst
             of forecasts (~30 KB each, many devices due at once) overflowed the receiver and waited for repair -->
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="gazecast_participant" is_default_profile="true">
      <rtps>
        <builtin>
          <!-- Announce often: on loopback with unicast peers, a participant that missed another's first
               announcements otherwise waits a whole period (3 s by default) before they match. -->
          <discovery_config>
            <leaseDuration><sec>10</sec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>250000000</nanosec></leaseAnnouncement>
            <initialAnnouncements>
              <count>10</count>
              <period><sec>0</sec><nanosec>50000000</nanosec></period>
            </initialAnnouncements>
          </discovery_config>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
        <userTransports>
          <transport_id>loopback_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!-- sensors to server: KEEP_ALL, so a sample leaves the writer only once every reliable reader has it
         (KEEP_LAST would overwrite samples a slow reader has not acknowledged yet: gaps in the logger) -->
    <!-- Every writer heartbeats every 100 ms (Fast DDS: every 3 s). A reader acknowledges and asks for what it
         lost only when a heartbeat comes, and Fast DDS adds one to the data only once per send buffer
         (4 MiB, above) of it: at 3 s a datagram lost on a lossy link held its stream for up to 3 s
         (docs/deployment.md, "Heartbeats"). -->
    <data_writer profile_name="gaze_writer">
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><allocated_samples>256</allocated_samples></resourceLimitsQos>
      </topic>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_writer profile_name="hands_writer">
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><allocated_samples>256</allocated_samples></resourceLimitsQos>
      </topic>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_writer profile_name="objects_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>

    <!-- the server's inputs: a deep history holds the input window of every device without loss -->
    <data_reader profile_name="gaze_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1024</depth></historyQos></topic>
    </data_reader>
    <data_reader profile_name="hands_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1024</depth></historyQos></topic>
    </data_reader>
    <data_reader profile_name="objects_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
    </data_reader>

    <!-- server to clients: late joiners get the newest forecasts and status -->
    <!-- The depth is both what a late joiner gets and the slack a slow live reader has before it sees a gap. -->
    <data_writer profile_name="forecast_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos></topic>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="forecast_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>512</depth></historyQos></topic>
    </data_reader>
    <!-- 16 statuses: a late joiner gets the recent ones, a live reader 16 s of slack before it misses one. -->
    <data_writer profile_name="status_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="status_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
    </data_reader>
    <data_writer profile_name="assist_writer">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="assist_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos></topic>
    </data_reader>

    <!-- the logger records everything and must not lose a sample: volatile for sensor streams, transient
         local for the latched topics (a reader may not ask for more durability than the writer offers) -->
    <data_reader profile_name="logger_stream_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4096</depth></historyQos></topic>
    </data_reader>
    <data_reader profile_name="logger_latched_reader">
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4096</depth></historyQos></topic>
    </data_reader>
  </profiles>
</dds>
