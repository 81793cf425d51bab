// The ground-station federate `skyfed-ground` (issue 8; docs/ground.md "The federate"): downlink
// RadioFrames delivered by the link in, through skyfed_ground_core (decoding, archive, events,
// commanding, web page), signed telecommands and heartbeats out on RadioFrame.uplink.tx.
#pragma once

namespace skyfed::ground {

// Registers federate type "ground" (scenario name `ground` for the only vehicle of `vehicles:`,
// or `ground/<vehicle>`), run by the executable "skyfed-ground".
void register_ground_federate();

}  // namespace skyfed::ground
