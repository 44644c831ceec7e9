#pragma once
// The programs' counters of the link (summary.json, sensor_summary.json): what the wire did,
// beside the results.

namespace mapcomm::runtime {

/// The Actor's counters of summary.json, cumulative over the run (all incarnations).
struct ActorCounters {
  int rejectedSamples = 0, duplicateSamples = 0, planResends = 0, sensorTimeouts = 0, foreignSamples = 0;
};

/// The Sensor's counters of sensor_summary.json (this incarnation's).
struct SensorCounters {
  int rejected = 0;
  int duplicates = 0;
  int resends = 0;  // abstractions sent again (answering a resent plan, or the backstop)
};

}  // namespace mapcomm::runtime
