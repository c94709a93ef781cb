// The rotation that best maps one centred point cloud onto another (least squares), as Kabsch's
// SVD gives it, found instead as the dominant eigenvector of Horn's 4x4 quaternion matrix with
// Newton's method on its characteristic polynomial (Theobald's QCP). Registration solves this per
// frame and foot, and a 3x3 Jacobi SVD was half of the whole analysis time.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <span>

namespace holostep::stance {

// `h` = sum over points of ref_k * cur_k^T, both centred. Returns the proper rotation R that
// maximises sum cur_k . (R ref_k). When that rotation is (nearly) not unique, e.g. for collinear
// points where any roll about the line fits, the quaternion route is ill-conditioned and the
// answer comes from the SVD, so both routes give Kabsch's rotation wherever it is well defined.
// `lambda_upper` (optional) bounds the fit's score from above and speeds it up: half the sum of
// both clouds' squared norms is such a bound, tight when the clouds match.
Eigen::Matrix3d best_rotation(const Eigen::Matrix3d& h,
                              double lambda_upper = std::numeric_limits<double>::infinity());

// The direction of R_i d for each cloud's best rotation R_i (out[i] = s_i R_i d with s_i > 0):
// what a heading needs, without normalising the quaternion or building the matrix. Eight clouds
// at a time, two per vector register, with their Newton iterations in lockstep so independent
// fits overlap in the CPU; a converged root may take an extra Newton step, so it agrees with
// best_rotation to rounding.
void best_rotated_directions(std::span<const Eigen::Matrix3d> h,
                             std::span<const double> lambda_upper, const Eigen::Vector3d& d,
                             std::span<Eigen::Vector3d> out);

// Kabsch by SVD: R = V diag(1, 1, sign det(V U^T)) U^T. The reference and the fallback.
Eigen::Matrix3d best_rotation_svd(const Eigen::Matrix3d& h);

}  // namespace holostep::stance
