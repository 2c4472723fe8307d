// Parameter validation: defaults are usable, bad values are named.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "estimator/tactile_odometry.h"

namespace tacsim::estimator {
namespace {

std::string ErrorFor(void (*mutate)(EstimatorParams*)) {
  EstimatorParams p;
  mutate(&p);
  return TactileOdometry::ValidateParams(p);
}

TEST(EstimatorParamsTest, DefaultsArePaperAndValid) {
  const EstimatorParams p;
  EXPECT_EQ(TactileOdometry::ValidateParams(p), "") << "validation of the defaults";
  EXPECT_TRUE(p.ik_use_tilt) << "default ik_use_tilt (paper eq 5 with eq 1)";
  EXPECT_EQ(p.tilt_source, "ee_imu") << "default tilt_source";
  EXPECT_EQ(p.median_window, 1) << "default median_window";
  EXPECT_EQ(p.median_spike_counts, 0) << "default median_spike_counts (pure median)";
}

TEST(EstimatorParamsTest, BadValuesAreNamed) {
  EXPECT_NE(ErrorFor([](EstimatorParams* p) { p->median_window = 2; }).find("median_window"),
            std::string::npos)
      << "error for an even median window";
  EXPECT_NE(ErrorFor([](EstimatorParams* p) { p->median_window = 11; }).find("median_window"),
            std::string::npos)
      << "error for median_window above the maximum";
  EXPECT_NE(ErrorFor([](EstimatorParams* p) { p->median_window = 0; }).find("median_window"),
            std::string::npos)
      << "error for median_window 0";
  EXPECT_NE(ErrorFor([](EstimatorParams* p) { p->k_scale = 0.0; }).find("k_scale"),
            std::string::npos)
      << "error for k_scale 0";
  EXPECT_NE(ErrorFor([](EstimatorParams* p) { p->counts_per_rev = 0; }).find("counts_per_rev"),
            std::string::npos)
      << "error for counts_per_rev 0";
  EXPECT_NE(ErrorFor([](EstimatorParams* p) { p->ball_diameter_m = -1.0; }).find("ball_diameter_m"),
            std::string::npos)
      << "error for a negative diameter";
  EXPECT_NE(ErrorFor([](EstimatorParams* p) { p->tilt_source = "mocap"; }).find("tilt_source"),
            std::string::npos)
      << "error for an unknown tilt_source";
  EXPECT_NE(
      ErrorFor([](EstimatorParams* p) { p->median_spike_counts = -1; }).find("median_spike_counts"),
      std::string::npos)
      << "error for a negative spike gate";
  EXPECT_EQ(ErrorFor([](EstimatorParams* p) { p->median_window = 9; }), "")
      << "median_window 9 is allowed";
}

TEST(EstimatorParamsTest, ConstructorRejectsBadParams) {
  EstimatorParams p;
  p.median_window = 4;
  EXPECT_THROW(TactileOdometry{p}, std::invalid_argument) << "construction with median_window 4";
}

// every field listed in Serialize, including the added ones
struct KeyCollector {
  std::string keys;
  template <typename T>
  void Visit(const char* name, T*, const char*) {
    keys += std::string(name) + ",";
  }
};

TEST(EstimatorParamsTest, SerializeListsTheOptions) {
  EstimatorParams p;
  KeyCollector c;
  p.Serialize(&c);
  EXPECT_EQ(c.keys,
            "k_scale,phi_offset_deg,median_window,ball_diameter_m,counts_per_rev,"
            "median_spike_counts,ik_use_tilt,tilt_source,tilt_compensation,attitude_pairing,fusion,"
            "second_ball_diameter_m,second_counts_per_rev,second_sign_x,second_sign_z,"
            "slip_margin_counts,slip_ratio,slip_noise_m_per_sqrtm,inertial,")
      << "keys visited by EstimatorParams::Serialize";
}

}  // namespace
}  // namespace tacsim::estimator
