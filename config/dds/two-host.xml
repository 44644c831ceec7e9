<?xml version="1.0" encoding="UTF-8" ?>
<!--
  mapcomm DDS profile: TWO HOSTS over UDPv4.

  For the Actor and the Sensor on two machines (or two network namespaces joined by a veth pair)
  on one network segment. NOT for the machines of the project's CI: this profile puts DDS traffic
  on every network interface.
  - one UDPv4 transport, no interface whitelist (every interface), builtin transports off (no
    shared memory, which would not work across hosts anyway and hides real datagrams on one host);
  - default discovery: SPDP multicast to 239.255.0.1:7400 on every interface, plus unicast;
  - where multicast does not pass (routed networks, some Wi-Fi), name the other host:
    MAPCOMM_DDS_PEERS=192.168.1.20 (comma-separated IPv4 addresses) or the program's peers
    option; DdsSession adds them to the builtin initial peers list;
  - the lean protocol's topics, as in loopback.xml (BEST_EFFORT data, the programs resend);
  - static endpoint discovery, as in loopback.xml (no SEDP; both hosts must use this same file,
    and a monitor needs a profile with dynamic discovery: config/dds/README.md, "Discovery").
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>mapcomm_udp_any</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="mapcomm_participant">
      <rtps>
        <name>mapcomm</name>
        <userTransports>
          <transport_id>mapcomm_udp_any</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <EDP>STATIC</EDP>
          </discovery_config>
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
