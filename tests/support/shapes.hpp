#pragma once
// Seeded synthetic shapes with known surfaces, for tests.
#include "pcsd/core/random.hpp"
#include "pcsd/core/types.hpp"

#include <cmath>
#include <string>

namespace pcsd::test {

/// n points uniform on the sphere of radius r centred at the origin.
inline Points sphere(std::size_t n, double r, std::uint64_t seed) {
  Rng rng(seed);
  Points p(n);
  for (auto& x : p) {
    Vec3 v;
    do v = rng.normal3();
    while (v.norm() < 1e-9);
    x = r * v.normalized();
  }
  return p;
}

/// n points uniform on the square [-s/2, s/2]² of the plane z = 0.
inline Points plane(std::size_t n, double s, std::uint64_t seed) {
  Rng rng(seed);
  Points p(n);
  for (auto& x : p) x = Vec3((rng.uniform() - 0.5) * s, (rng.uniform() - 0.5) * s, 0.0);
  return p;
}

/// n points uniform on the surface of the axis-aligned cube [-s/2, s/2]³.
inline Points cube(std::size_t n, double s, std::uint64_t seed) {
  Rng rng(seed);
  Points p(n);
  for (auto& x : p) {
    const int face = static_cast<int>(rng.below(6));
    const double u = (rng.uniform() - 0.5) * s, v = (rng.uniform() - 0.5) * s, w = (face % 2 ? 0.5 : -0.5) * s;
    const int axis = face / 2;
    x = axis == 0 ? Vec3(w, u, v) : axis == 1 ? Vec3(u, w, v) : Vec3(u, v, w);
  }
  return p;
}

/// Distance of a point to the surface of the cube [-s/2, s/2]³.
inline double cube_distance(const Vec3& x, double s) {
  const Vec3 q = x.cwiseAbs() - Vec3::Constant(s / 2);
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside > 0 ? outside : -inside;
}

/// A triangulated UV sphere of radius r (for mesh-distance tests).
inline Mesh uv_sphere(int rings, int segments, double r) {
  Mesh m;
  const double pi = 3.14159265358979323846;
  m.vertices.emplace_back(0, 0, r);
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = pi * i / rings, ph = 2 * pi * j / segments;
      m.vertices.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  m.vertices.emplace_back(0, 0, -r);
  const Index south = static_cast<Index>(m.vertices.size() - 1);
  auto ring = [&](int i, int j) { return static_cast<Index>(1 + (i - 1) * segments + (j % segments)); };
  for (int j = 0; j < segments; ++j) m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < segments; ++j) m.triangles.push_back({south, ring(rings - 1, j + 1), ring(rings - 1, j)});
  return m;
}

/// Adds i.i.d. Gaussian noise (kept here so tests do not depend on the metrics module).
inline Points noisy(const Points& p, double sigma, std::uint64_t seed) {
  Rng rng(seed);
  Points out(p);
  for (auto& x : out) x += sigma * rng.normal3();
  return out;
}

}  // namespace pcsd::test
