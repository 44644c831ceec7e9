<?xml version="1.0" encoding="UTF-8" ?>
<!--
  mapcomm DDS profile: LOOPBACK ONLY, the lean protocol (the default).

  For the Actor and the Sensor on one host, and for every test. No DDS packet leaves the host:
  one UDPv4 transport whose interface whitelist is 127.0.0.1, the builtin transports (UDPv4 on
  every interface + shared memory) off, an explicit metatraffic unicast locator and no metatraffic
  multicast locator (so SPDP never multicasts), the initial peer 127.0.0.1.

  Topics (config/dds/README.md): the data topics are BEST_EFFORT, since the programs acknowledge
  and resend themselves (docs/protocol.md); the hello topic is RELIABLE and TRANSIENT_LOCAL.
  loopback-reliable.xml keeps the RELIABLE data topics and the discovery of earlier versions.

  Discovery, with the fewest bytes (measured in docs/results/payload/README.md, "Discovery"):
  DdsSession also strips the statistics submessage from every datagram, the statistics
  properties from every participant announcement, and the first announcement (which Fast DDS 2.9
  sends before it listens; transport/StatisticsStrippingTransport.hpp).
  1. maxInitialPeersRange 2: announcements go to the ports of participant ids 0 and 1 (the pair)
     only. A participant with any higher id (a monitor, a recorder) announces itself to them and
     is answered at once, so it is found within about 100 ms. Two participants that BOTH have ids
     of 2 or more never meet, though: several pairs on one domain need loopback-shared.xml
     (range 8). mapcomm-run gives every run a DDS domain of its own.
  2. initialAnnouncements: one, 100 ms after start (the skipped first one's replacement).
  3. leaseAnnouncement 10 s, leaseDuration 30 s: periodic announcements only keep the lease; the
     programs notice a silent peer themselves (step and peer timeouts).
  4. No writer liveliness protocol: the endpoints use AUTOMATIC liveliness with an infinite lease.
  5. Static endpoint discovery (<EDP>STATIC</EDP>): no SEDP message at all. DdsSession describes
     every role's endpoints to Fast DDS from this file's topic profiles (transport/src/
     StaticDiscovery.hpp), and each participant announces only its endpoints' ids in SPDP. So both
     programs must use the same profile file, and a third participant (a monitor, a recorder,
     another DDS implementation) sees no endpoint of theirs: run with loopback-shared.xml, which
     discovers endpoints dynamically, to attach one (config/dds/README.md, "Discovery").
  DdsSession creates its participant from the participant profile "mapcomm_participant".
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>mapcomm_udp_loopback</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>2</maxInitialPeersRange>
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
          <discovery_config>
            <EDP>STATIC</EDP>
            <leaseDuration>
              <sec>30</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>10</sec>
            </leaseAnnouncement>
            <initialAnnouncements>
              <count>1</count>
              <period>
                <nanosec>100000000</nanosec>
              </period>
            </initialAnnouncements>
          </discovery_config>
          <use_WriterLivelinessProtocol>false</use_WriterLivelinessProtocol>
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
