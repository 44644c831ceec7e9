#pragma once
// Process-wide allocator setting for the step loop's latency: large per-step buffers (estimates,
// path weights, solver right-hand sides, a few hundred KB each) are otherwise mapped and unmapped
// or trimmed from the heap every step, and the page faults that follow double the encoder's time
// per step (measured on Scenario 1: p99 8.7 ms -> 4.8 ms). Call once at the start of main() (the
// programs, through app::keepFreedMemory) or when the Python module is imported.
namespace mapcomm::io {

void keepFreedMemory();

}  // namespace mapcomm::io
