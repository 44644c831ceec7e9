<?xml version="1.0" encoding="UTF-8" ?>
<!--
  mapcomm DDS profile: LOOPBACK ONLY, with the fewest discovery bytes (issue 9, part 5).
  A proposal beside loopback.xml and loopback-lean.xml; DdsSession creates its participant from
  the participant profile "mapcomm_participant" below.

  Network: as loopback.xml. One UDPv4 transport whose interface whitelist is 127.0.0.1, builtin
  transports (UDPv4 on every interface + SHM) off, an explicit metatraffic unicast locator and
  no metatraffic multicast locator (so SPDP never multicasts), initial peer 127.0.0.1. No DDS
  packet leaves the host.

  NEEDS the code side: DdsSession must call mapcomm::transport::stripStatistics(qos) on the QoS of
  this profile (transport/include/mapcomm/transport/StatisticsStrippingTransport.hpp). It
  (a) removes the 60-byte statistics submessage 0x80 from every datagram, (b) removes the
  statistics module's physical-data properties from each SPDP DATA(p) (424 -> 272 bytes), and
  (c) skips the participant's first announcement, which Fast DDS 2.9 sends before it listens.
  Without (c) the single initial announcement below is not enough: see 2.

  How SPDP chooses destinations in Fast DDS 2.9 (read in the 2.9.1 sources):
  - PDPSimple::createPDPEndpoints: the SPDP writer is a best-effort StatelessWriter whose fixed
    locators are the initial peers; a port-less peer 127.0.0.1 becomes the metatraffic unicast
    ports of participant ids 0 .. maxInitialPeersRange-1 (7410 + 250 * domain + 2 * id,
    UDPv4Transport::configureInitialPeerLocator). Every announcement goes to all of them, the
    participant's own port included.
  - PDPSimple::assignRemoteEndpoints: each discovered participant's SPDP reader (its metatraffic
    locators from its DATA(p)) is added as a matched reader, and unsent_changes_reset() sends this
    participant's DATA(p) at once to all fixed locators and matched readers (not deduplicated: a
    peer that is also an initial peer gets two copies). So a newly discovered participant gets an
    immediate answer, whatever its id.
  - Participant ids: each process counts from 0 (RTPSDomainImpl::getNewId); a busy metatraffic
    port moves the participant up by participantIDGain (RTPSParticipantImpl::createReceiverResources
    with mutation), so on one host the ids follow the start order.
  Consequence: a participant with ANY id is found within about the initial-announcement period
  (measured below: 100 ms) by the participants on ids 0 .. maxInitialPeersRange-1, because ITS
  announcements reach them and they answer at once. What a range of 2 does not cover: two
  participants that BOTH have ids >= 2 never meet (for example a second Actor/Sensor pair in the
  same domain, or a pair started after two monitors). mapcomm-run gives every run a domain of its
  own, so a second pair normally has its own domain; for the other cases use range 4 (ids up to 3
  meet each other, +2.8 KB per run) or 8 (ids up to 7, +8.2 KB per run), measured below.

  Settings, why, and what each changed (tiny scenario, AS, two processes, all UDP bytes of the run
  on lo classified by bench/payload/payload_report.py; discovery = SPDP + SEDP + WLP, plus the
  hello topic; three runs each; every run with stripStatistics applied):
  1. maxInitialPeersRange 2 (default 4): ids 0 and 1, the pair. Each announcement goes to 2 ports
     instead of 4 (or 8): range 2 / 4 / 8 = 10.6 / 13.4 / 18.8 KB discovery + hello per run
     (mean of 3 runs each, 10.4-10.9 / 13.3-13.6 / 18.3-19.1 KB).
  2. initialAnnouncements: count 1, period 100 ms (default 5 x 100 ms). One announcement that
     replaces the skipped first one (stripStatistics (c)), 100 ms after start, when the
     participant listens. Why the skip is needed: Fast DDS answers a new participant at once and
     once only, and an answer that arrives before the newcomer listens is lost; the newcomer then
     waits for the other side's next announcement. Measured without the skip (range 2,
     announcement period 5 s): count 0 stalled 3 of 3 runs for 5 s (26 KB, 20 KB of it SEDP
     repeating towards the participant that did not know its peer), count 1 stalled 1 of 3, count
     3 x 300 ms 0 of 3 (11.3 KB); range 8 stalled 2 of 4 runs. With the skip and count 1: no
     stall in 9 runs (ranges 2, 4, 8), and no run waits for a periodic announcement.
  3. leaseAnnouncement 10 s, leaseDuration 30 s (defaults 3 s / 20 s): periodic announcements
     only keep the lease; a run of the tiny or Mars scenario (2-4 s) sends none after start-up.
     Nobody waits for them any more (2.). A crashed peer is forgotten after 30 s; the programs
     notice a silent peer themselves (step and peer timeouts).
  4. use_WriterLivelinessProtocol false: the mapcomm endpoints use AUTOMATIC liveliness with an
     infinite lease, so WLP has nothing to assert (loopback.xml: 0.4-0.7 KB of WLP per run).
  Result: 10.6 KB per run (10.4-10.9) against 21.6 KB for loopback.xml and 15.8 KB for
  loopback-lean.xml measured the same way (with stripStatistics), and 27-42 KB before.
  What is left of it: SEDP 5.4-6.0 KB (fixed by Fast DDS: all QoS are announced, builtin
  heartbeat period 1 s in EDPSimple.cpp, no XML setting), hello 0.9-1.2 KB, SPDP 3.4-3.7 KB
  (11 DATA(p) of 272 bytes, 5 dispose messages of 144 bytes).

  Commands (run from the repository root, root or CAP_NET_RAW for the capture on lo):
    bench/payload/run-payload-bench \
      - -scenario "$(build/tests/bin/mapcomm-write-tiny-scenario /tmp/tiny)" - -frameworks as \
      - -no-plots - -domain 156 - -profile config/dds/loopback.xml - -profile config/dds/loopback-lean.xml \
      - -profile config/dds/loopback-lean-discovery.xml - -out /tmp/bench
    (written "- -" here because XML comments cannot hold two dashes), three times; the sums of
    the discovery:* and hello rows of payload.csv.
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
  </profiles>
</dds>
