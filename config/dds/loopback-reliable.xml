<?xml version="1.0" encoding="UTF-8" ?>
<!--
  mapcomm DDS profile: LOOPBACK ONLY, with RELIABLE data topics (the protocol before issue 9).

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
  Topics: the data topics are RELIABLE (RTPS repairs losses; the programs' resends are then
  duplicates it ignores). Select with --profile config/dds/loopback-reliable.xml on BOTH programs
  (or mapcomm-run --profile), since a RELIABLE reader does not match a BEST_EFFORT writer.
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

    <!-- Data topics: RELIABLE, as before the lean protocol (the programs' own resends then
         only repeat what RTPS already repairs). Heartbeats every 100 ms (default 3 s) so that a
         lost datagram is repaired within about one period; KEEP_LAST 64 leaves room for a
         reader that falls behind without blocking the writer on a dead peer. -->
    <data_writer profile_name="mapcomm_abstraction">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="mapcomm_abstraction">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>
    <data_writer profile_name="mapcomm_plan">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="mapcomm_plan">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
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
