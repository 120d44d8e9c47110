// This file is part of the beem module. See README.md at the top of the repository.
#include "perf_precomp.hpp"

CV_PERF_TEST_MAIN(beem)
