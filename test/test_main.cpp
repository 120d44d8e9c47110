// This file is part of the beem module. See README.md at the top of the repository.
#include "test_precomp.hpp"

CV_TEST_MAIN("")
