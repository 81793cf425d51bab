// Main of skyfed-ground: the ground-station federate (docs/ground.md "The federate"); the harness
// (federates/dds/runtime.h) does the rest.
#include "dds/runtime.h"
#include "ground/federate.h"

int main(int c, char** v) {
  skyfed::ground::register_ground_federate();
  return skyfed::dds::federate_main(c, v);
}
