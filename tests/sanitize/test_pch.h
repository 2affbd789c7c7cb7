#pragma once
// The precompiled header of the test programs in the instrumented tree (BRAVER_TEST_PCH,
// cmake/sanitize.cmake): the third-party headers most test files include, parsed once instead of
// once per test program. Only headers that do not change with the project's sources.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
