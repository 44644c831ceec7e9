<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS 0.10 configuration for the interop test: LOOPBACK ONLY, like config/dds/loopback.xml.
  - the one interface 127.0.0.1, and no multicast at all (AllowMulticast false), so SPDP is
    unicast and no packet leaves the host;
  - the peer 127.0.0.1 without a port: Cyclone announces to the well-known unicast ports of
    participant indices 0..MaxAutoParticipantIndex (7410 + 250 * domain + 2 * index, the RTPS
    default mapping that Fast DDS uses too), where the Fast DDS participants listen;
  - an automatic participant index, so that Fast DDS (which announces to the same kind of ports)
    finds this reader, and the reader takes a free index;
  - participant announcements every 100 ms instead of every 30 s (test traffic only), a safety
    net for a Fast DDS side without mapcomm::transport::skipFirstAnnouncement: Fast DDS 2.9 sends
    its first announcement before it listens (BuiltinProtocols::enable announces, then
    RTPSParticipantImpl::enable registers the receivers), and Cyclone answers a new participant
    within a millisecond, once; when that answer falls into the gap, the Fast DDS participant only
    learns of this reader at Cyclone's next periodic announcement. Measured with the tiny
    scenario and the 30 s default: without the skip 3 of 6 runs lost every sample; with the skip
    (DdsSession calling stripStatistics) 6 of 6 runs received all 40.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>
      <SPDPInterval>100 ms</SPDPInterval>
    </Discovery>
  </Domain>
</CycloneDDS>
