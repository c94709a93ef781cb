// The quaternion (QCP) rotation against Kabsch's SVD, which is computed by a different algorithm
// (Eigen's Jacobi SVD), on clouds shaped like foot marker sets and on degenerate ones.
#include "analysis/stance/rigid_fit.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>
#include <vector>

namespace holostep::stance {
namespace {

struct Clouds {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  double bound = 0.0;
};

// h = sum ref_k cur_k^T of the centred clouds, cur = rot * ref + noise.
Clouds make_clouds(const std::vector<Eigen::Vector3d>& ref, const Eigen::Matrix3d& rot,
                   double noise, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, noise);
  std::vector<Eigen::Vector3d> cur;
  Eigen::Vector3d pm = Eigen::Vector3d::Zero();
  Eigen::Vector3d qm = Eigen::Vector3d::Zero();
  for (const auto& p : ref) {
    cur.push_back(rot * p + Eigen::Vector3d(0.3, -1.2, 0.05) +
                  Eigen::Vector3d(g(rng), g(rng), g(rng)));
    pm += p;
    qm += cur.back();
  }
  pm /= static_cast<double>(ref.size());
  qm /= static_cast<double>(ref.size());
  Clouds c;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    c.h += (ref[k] - pm) * (cur[k] - qm).transpose();
    c.bound += 0.5 * ((ref[k] - pm).squaredNorm() + (cur[k] - qm).squaredNorm());
  }
  return c;
}

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized().toRotationMatrix();
}

// Three to five points of a foot (heel, toes, ankle), metres, like the seed's marker layout.
std::vector<Eigen::Vector3d> foot_cloud(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  const Eigen::Vector3d base[5] = {{-0.10, 0.0, 0.03},
                                   {0.12, 0.04, 0.02},
                                   {0.12, -0.04, 0.02},
                                   {-0.02, 0.0, 0.08},
                                   {0.05, 0.05, 0.04}};
  std::vector<Eigen::Vector3d> ref;
  ref.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) ref.push_back(base[k] + Eigen::Vector3d(u(rng), u(rng), u(rng)));
  return ref;
}

TEST(RigidFit, MatchesKabschSvdOnFootClouds) {
  std::mt19937 rng(12);
  double worst = 0.0;
  for (int trial = 0; trial < 20000; ++trial) {
    const auto ref = foot_cloud(rng, 3 + trial % 3);
    const double noise = (trial % 4) * 0.002;  // 0 to 6 mm of marker noise
    const Clouds c = make_clouds(ref, random_rotation(rng), noise, rng);
    const Eigen::Matrix3d fast = best_rotation(c.h, c.bound);
    const Eigen::Matrix3d svd = best_rotation_svd(c.h);
    worst = std::max(worst, (fast - svd).cwiseAbs().maxCoeff());
    ASSERT_NEAR(fast.determinant(), 1.0, 1e-12);
  }
  EXPECT_LT(worst, 1e-9) << "largest element difference from the SVD";
}

TEST(RigidFit, RecoversAnExactRotationWithAndWithoutBound) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Matrix3d rot = random_rotation(rng);
    const Clouds c = make_clouds(foot_cloud(rng, 4), rot, 0.0, rng);
    EXPECT_LT((best_rotation(c.h, c.bound) - rot).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((best_rotation(c.h) - rot).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(RigidFit, PlanarCloudGivesAProperRotationNotAReflection) {
  // Three points always lie in a plane; with the current cloud mirrored through it the SVD's
  // unconstrained answer is a reflection, and Kabsch's sign correction is needed.
  std::mt19937 rng(5);
  const std::vector<Eigen::Vector3d> ref = {{-0.1, 0, 0}, {0.12, 0.04, 0}, {0.12, -0.04, 0}};
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
  mirror(1, 1) = -1.0;
  const Clouds c = make_clouds(ref, mirror, 0.0, rng);
  const Eigen::Matrix3d fast = best_rotation(c.h, c.bound);
  EXPECT_NEAR(fast.determinant(), 1.0, 1e-12);
  EXPECT_LT((fast - best_rotation_svd(c.h)).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(RigidFit, CollinearCloudFallsBackToTheSvd) {
  // Any roll about the line fits: the rotation is not unique and the SVD's choice is returned.
  std::mt19937 rng(8);
  const std::vector<Eigen::Vector3d> ref = {{-0.1, 0, 0.02}, {0.05, 0, 0.02}, {0.15, 0, 0.02}};
  for (int trial = 0; trial < 100; ++trial) {
    const Clouds c = make_clouds(ref, random_rotation(rng), 0.0, rng);
    EXPECT_EQ(best_rotation(c.h, c.bound), best_rotation_svd(c.h));
  }
}

TEST(RigidFit, NearlyCollinearCloudStillMatchesTheSvd) {
  // Skeleton feet (ankle, toe, toe end) are close to a line: 2 mm off it here.
  std::mt19937 rng(9);
  const std::vector<Eigen::Vector3d> ref = {{-0.1, 0, 0.08}, {0.05, 0.002, 0.0}, {0.15, 0, 0.0}};
  for (int trial = 0; trial < 1000; ++trial) {
    const Clouds c = make_clouds(ref, random_rotation(rng), 0.0, rng);
    EXPECT_LT((best_rotation(c.h, c.bound) - best_rotation_svd(c.h)).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(RigidFit, ZeroCloudGivesIdentity) {
  EXPECT_EQ(best_rotation(Eigen::Matrix3d::Zero()), Eigen::Matrix3d::Identity());
}

TEST(RigidFit, BatchDirectionsMatchOneRotationAtATime) {
  // Noise-free, noisy, collinear (SVD fallback) and zero clouds mixed, and a tail that is not a
  // multiple of the batch width.
  std::mt19937 rng(21);
  std::vector<Eigen::Matrix3d> h;
  std::vector<double> bound;
  const std::vector<Eigen::Vector3d> line = {{-0.1, 0, 0.02}, {0.05, 0, 0.02}, {0.15, 0, 0.02}};
  for (int trial = 0; trial < 1003; ++trial) {
    const Clouds c = trial % 17 == 0 ? make_clouds(line, random_rotation(rng), 0.0, rng)
                                     : make_clouds(foot_cloud(rng, 3 + trial % 3),
                                                   random_rotation(rng), (trial % 5) * 0.002, rng);
    h.push_back(trial % 101 == 0 ? Eigen::Matrix3d::Zero() : c.h);
    bound.push_back(c.bound);
  }
  const Eigen::Vector3d d(0.8, -0.6, 0.0);  // a horizontal foot direction
  std::vector<Eigen::Vector3d> batch(h.size());
  best_rotated_directions(h, bound, d, batch);
  for (std::size_t i = 0; i < h.size(); ++i) {
    // Same direction (the batch's length is not normalised, but never reversed).
    const Eigen::Vector3d one = best_rotation(h[i], bound[i]) * d;
    ASSERT_GT(batch[i].norm(), 0.0) << i;
    EXPECT_LT((batch[i].normalized() - one).cwiseAbs().maxCoeff(), 1e-12) << i;
  }
}

}  // namespace
}  // namespace holostep::stance
