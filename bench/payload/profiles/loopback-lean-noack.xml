<?xml version="1.0" encoding="UTF-8" ?>
<!--
  EXPERIMENT for the payload benchmark, not a profile to run the robots with:
  config/dds/loopback-lean.xml plus positive acknowledgements off on every user topic.
  Used by docs/results/payload (before / after table); the result was that it does not pay:

  - <disablePositiveAcks> in the default data_writer / data_reader profiles: the reader no longer
    answers each HEARTBEAT with an ACKNACK (it still sends a negative one for a gap and the writer
    still repairs it). The writer treats a sample as acknowledged <duration> after writing it and
    then neither repairs it nor hands it to a reader that matches later. XML cannot scope the
    default profile to a topic (DdsSession takes one default QoS for all three), so it also hits
    the TRANSIENT_LOCAL hello of the start-up handshake: with a 200 ms duration a hello was lost
    (and with it the whole informed run) in 4 of 10 mapcomm-run runs of the tiny scenario; with
    1 s in none of 30, with 30 s (the programs' handshake timeout, used here) in none of 20.
  - But the writers heartbeat every 100 ms for as long as a sample is "unacknowledged", i.e.
    <duration> after every write: the hello writers of both sides heartbeat through the first 30 s
    of every run, and after the last sample the data writers heartbeat until the program exits.
    DdsSession::flush() can no longer learn that everything arrived and waits its full 2 s.
    Measured: fewer abstraction-topic control bytes during the loop, more bytes over a whole run.
  Use the same profile on both sides: readers with positive ACKs off do not match writers with
  them on.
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
            <leaseDuration>
              <sec>30</sec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>10</sec>
            </leaseAnnouncement>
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

    <data_writer profile_name="mapcomm_lean_noack_writer" is_default_profile="true">
      <qos>
        <disablePositiveAcks>
          <enabled>true</enabled>
          <duration>
            <sec>30</sec>
          </duration>
        </disablePositiveAcks>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
      </qos>
    </data_writer>

    <data_reader profile_name="mapcomm_lean_noack_reader" is_default_profile="true">
      <qos>
        <disablePositiveAcks>
          <enabled>true</enabled>
        </disablePositiveAcks>
      </qos>
    </data_reader>
  </profiles>
</dds>
