<?xml version="1.0" encoding="UTF-8" ?>
<!--
  mapcomm DDS profile: LOOPBACK ONLY, with less protocol traffic than loopback.xml (issue 5).

  The transport and the discovery addressing are those of loopback.xml (UDPv4 on 127.0.0.1 only,
  builtin transports off, no SPDP multicast, initial peer 127.0.0.1), so no DDS packet leaves the
  host. The delivery guarantee is unchanged: the user topics stay RELIABLE with DdsSession's
  100 ms heartbeat and positive acknowledgements. Use the same profile on both sides (mapcomm-run
  passes its profile to both programs). Measured with bench/payload/run-payload-bench, see
  docs/results/payload/README.md.

  What changes, and what it costs:
  1. SPDP announcements every 10 s instead of 3 s (lease 30 s instead of 20 s). A crashed peer's
     DDS state is dropped after 30 s instead of 20 s; the programs detect a silent peer
     themselves (step and peer timeouts), not through the lease.
  2. Initial peers only for participant ids 0 and 1 (maxInitialPeersRange 2): the Sensor and the
     Actor. The default (4) also announces to the ports of ids 2 and 3, where nobody listens on a
     two-robot host. A third participant in the same domain (a second Actor, a monitoring tool)
     would not be found through the initial peers: use loopback.xml for that.
  3. No writer liveliness protocol (WLP): the mapcomm endpoints use the default AUTOMATIC
     liveliness with an infinite lease, for which WLP has nothing to assert.
  4. No HEARTBEAT piggy-backed on DATA (<disable_heartbeat_piggyback> in the default data_writer
     profile). Fast DDS now and then appends a 32-byte HEARTBEAT to a DATA datagram; measured on
     the tiny scenario with 100 abstractions: 13 of 100 FI abstraction datagrams had one, no AS
     datagram. Without it a loss is noticed at the next periodic heartbeat (at most 100 ms).

  NOT changeable by XML, though it is most of the per-message overhead:
  - the 60-byte vendor submessage 0x80 that Fast DDS appends to every datagram: it is compiled
    in with FASTDDS_STATISTICS (Debian's build has it) and has no runtime switch, XML element or
    property in Fast DDS 2.9 (the "fastdds.statistics" property only enables statistics
    DataWriters, which add traffic);
  - INFO_DST (16) and INFO_TS (12), which Fast DDS writes before every DATA to a known peer;
  - reliability, durability, history depth and the heartbeat period of the three topics:
    DdsSession sets them in code after taking the XML defaults (BEST_EFFORT, or positive ACKs
    off for the data topics only, need a code change: docs/results/payload/README.md).
  Positive ACKs off for all topics IS possible by XML but does not pay:
  bench/payload/profiles/loopback-lean-noack.xml explains why.

  DdsSession creates its participant from the participant profile "mapcomm_participant"; the
  data_writer profile below is the default (is_default_profile) that the session's publisher
  starts from before it sets its own QoS.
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

    <data_writer profile_name="mapcomm_lean_writer" is_default_profile="true">
      <qos>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
      </qos>
    </data_writer>
  </profiles>
</dds>
