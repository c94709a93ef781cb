// The same header check compiled as C++ (tests/plugin/header_check.c).
#include "header_check.c"  // NOLINT(bugprone-suspicious-include)
