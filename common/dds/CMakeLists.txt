# The DDS side: participants from the XML QoS profiles, typed endpoints, conversions to and from the wire types.
gazecast_layer(dds
  SOURCES src/participant.cpp src/convert.cpp src/message_json.cpp
  DEPENDS gazecast_core gazecast_msgs)
