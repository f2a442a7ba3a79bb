// The Fast DDS adapter module (libhexswarm_fastdds.so).
#include "transport/dds/vendor_module.h"
#include "transport/fastdds/fastdds_traits.h"

HEXSWARM_VENDOR_MODULE(hexswarm::fastdds::Traits)
