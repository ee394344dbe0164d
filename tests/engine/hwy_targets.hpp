#pragma once
// One gtest parameter per Highway target: every target compiled into the test executable
// (HWY_TARGETS of the including file) that this CPU supports, HWY_SCALAR included. The fixture
// restricts dynamic dispatch to the parameter's target for the duration of the test, so
// HWY_DYNAMIC_DISPATCH, in the test and in soc_core alike, runs that target's code.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "hwy/targets.h"

namespace soc::engine::test {

class TargetTest : public ::testing::TestWithParam<std::int64_t> {
 protected:
  void SetUp() override { hwy::SetSupportedTargetsForTest(GetParam()); }
  void TearDown() override { hwy::SetSupportedTargetsForTest(0); }
};

inline std::string target_name(const ::testing::TestParamInfo<std::int64_t>& info) {
  return hwy::TargetName(info.param);
}

}  // namespace soc::engine::test

// In the HWY_ONCE part of a file compiled with hwy/foreach_target.h.
#define SOC_INSTANTIATE_FOR_TARGETS(Suite)                                                       \
  INSTANTIATE_TEST_SUITE_P(Hwy, Suite, ::testing::ValuesIn(hwy::SupportedAndGeneratedTargets()), \
                           ::soc::engine::test::target_name)
