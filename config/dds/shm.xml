<?xml version="1.0" encoding="UTF-8" ?>
<!--
  mapcomm DDS profile: SHARED MEMORY ONLY.

  For the Actor and the Sensor as two processes on one host that share /dev/shm (one IPC
  namespace: with containers, use `ipc: host`). No network traffic at all, not even on loopback:
  discovery and data go through Fast DDS shared-memory segments and ports.
  Not usable across hosts or across IPC namespaces (the participants then never match).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>mapcomm_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="mapcomm_participant">
      <rtps>
        <name>mapcomm</name>
        <userTransports>
          <transport_id>mapcomm_shm</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
