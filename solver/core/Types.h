#pragma once
// Basic numeric types shared by the whole solver.

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products, quaternions
#include <Eigen/LU>        // 3x3 inverses

namespace keelson {

using Scalar = double;
using Label = std::int32_t;  // cell, face and point indices (OpenFOAM's label, 32-bit)
using Vec3 = Eigen::Vector3d;
using Tensor3 = Eigen::Matrix3d;

using ScalarList = std::vector<Scalar>;
using VectorList = std::vector<Vec3>;
using LabelList = std::vector<Label>;

}  // namespace keelson
