// The Cyclone DDS adapter module (libhexswarm_cyclonedds.so).
#include "transport/dds/vendor_module.h"
#include "transport/cyclonedds/cyclonedds_traits.h"

HEXSWARM_VENDOR_MODULE(hexswarm::cyclonedds::Traits)
