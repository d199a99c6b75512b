// The geometry of what the renderer draws (viz/renderer.cpp), apart from its
// OpenGL: the camera's matrices, the terrain as slabs of the unit mesh, the
// walking markers' generated meshes and where they are placed.
#pragma once

#include <vector>

#include "viz/viz.h"

namespace mrknee::viz {

// The view matrix of a camera at eye looking at target (gluLookAt).
Eigen::Matrix4d lookAt(const Vec3& eye, const Vec3& target, const Vec3& up);
// The camera's projection, orthographic or perspective (glOrtho, gluPerspective).
Eigen::Matrix4d projection(const Camera& c, double aspect, double near_m, double far_m);
// The terrain profile as slabs of the unit mesh, the level ground beyond its ends drawn 20 m further.
std::vector<Eigen::Affine3d> terrainSlabs(std::vector<Vec2> profile);

// The markers' unit meshes: a cylinder (cone false) or a cone along +y, radius
// 1, y from 0 to 1 (the ground reaction arrow's shaft and head), and a sphere
// of radius 1 (the hip's dot).
TriangleMesh revolved(bool cone);
TriangleMesh sphere();
// A unit mesh scaled, turned by angle_rad about z, lifted lift_m along its turned y, at origin.
Eigen::Affine3d placed(const Vec2& origin, double angle_rad, const Vec3& scale, double lift_m = 0);
// The unit cylinder from a to b with radius r, and the unit sphere at c with radius r.
Eigen::Affine3d segment(const Vec3& a, const Vec3& b, double r);
Eigen::Affine3d ball(const Vec3& c, double r);

}  // namespace mrknee::viz
