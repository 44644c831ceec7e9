<?xml version="1.0" encoding="UTF-8" ?>
<!--
  EXPERIMENT for the payload benchmark, not a profile to run the robots with: config/dds/loopback.xml
  with the data topics RELIABLE but positive acknowledgements off, the other lean option of issue 9
  ("RELIABLE with piggy-backed heartbeats and positive acks off, whichever is smaller").
  - Per-topic profiles (config/dds/README.md): only mapcomm_abstraction and mapcomm_plan change; the
    TRANSIENT_LOCAL hello keeps positive ACKs. (The earlier version of this file set positive ACKs
    off in the default data_writer / data_reader profiles and so also hit the hello of the
    handshake: a hello was lost in 4 of 10 runs with a 200 ms keep duration.)
  - A writer without positive ACKs treats a sample as acknowledged 1 s (<duration>) after writing it
    and heartbeats every 100 ms until then; the readers answer only a gap, with a negative ACKNACK.
  Compare with run-payload-bench, giving this file as a third profile after loopback-reliable.xml
  and loopback.xml (docs/results/payload/README.md).
  Use the same profile on both sides: readers with positive ACKs off do not match writers with them on.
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

    <!-- Data topics: RELIABLE with positive ACKs off (the readers send only negative ACKNACKs,
         for a gap); heartbeats piggy-back on DATA (Fast DDS's default) besides the periodic ones. -->
    <data_writer profile_name="mapcomm_abstraction">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <disablePositiveAcks>
          <enabled>true</enabled>
          <duration><sec>1</sec></duration>
        </disablePositiveAcks>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="mapcomm_abstraction">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <disablePositiveAcks>
          <enabled>true</enabled>
        </disablePositiveAcks>
      </qos>
    </data_reader>
    <data_writer profile_name="mapcomm_plan">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <disablePositiveAcks>
          <enabled>true</enabled>
          <duration><sec>1</sec></duration>
        </disablePositiveAcks>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="mapcomm_plan">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <disablePositiveAcks>
          <enabled>true</enabled>
        </disablePositiveAcks>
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
