#include "hexswarm/core/grid.h"
#include <gtest/gtest.h>
TEST(Grid, Placeholder) { hexswarm::Grid g({}); EXPECT_EQ(g.num_cells(), 1600); }
