// Chapter 04's program as a user runs it: its dump read back and splatted again here, the stats
// columns, and bad input.
#include <gtest/gtest.h>
