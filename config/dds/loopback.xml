<?xml version="1.0" encoding="UTF-8" ?>
<!--
  mapcomm DDS profile: LOOPBACK ONLY, the lean protocol (the default).

  For the Actor and the Sensor on one host, and for every test. No DDS packet leaves the host:
  - one UDPv4 transport whose interface whitelist is 127.0.0.1 only, and the builtin transports
    (UDPv4 on every interface + shared memory) switched off, so user data crosses real loopback
    UDP sockets as it would between hosts;
  - an explicit metatraffic unicast locator (address and port left to Fast DDS, i.e. the
    whitelisted interface and the domain's well-known unicast port) and no metatraffic multicast
    locator: with an explicit unicast list Fast DDS adds no default 239.255.0.1:7400 multicast
    locator, so SPDP never multicasts;
  - the initial peer 127.0.0.1 (port left to Fast DDS: the well-known unicast ports of the first
    participant ids of the domain), which is where participant announcements go instead.
  Topics (config/dds/README.md): the data topics are BEST_EFFORT, since the programs acknowledge
  and resend themselves (docs/protocol.md); the hello topic is RELIABLE and TRANSIENT_LOCAL.
  loopback-reliable.xml keeps the RELIABLE data topics of earlier versions.
  DdsSession creates its participant from the participant profile "mapcomm_participant" (every
  mapcomm profile file defines one; one profile file per process). Select another file with
  MAPCOMM_DDS_PROFILE or the program's profile option.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>mapcomm_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="mapcomm_participant">
      <rtps>
        <name>mapcomm</name>
        <userTransports>
          <transport_id>mapcomm_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4/>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- Data topics: BEST_EFFORT. The programs acknowledge and resend themselves
         (docs/protocol.md), so RTPS heartbeats and acknacks would only add bytes. -->
    <data_writer profile_name="mapcomm_abstraction">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="mapcomm_abstraction">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>
    <data_writer profile_name="mapcomm_plan">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_writer>
    <data_reader profile_name="mapcomm_plan">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- Hello: RELIABLE and TRANSIENT_LOCAL, so a late joiner still gets every peer's latest hello. -->
    <data_writer profile_name="mapcomm_hello">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="mapcomm_hello">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>
  </profiles>
</dds>
