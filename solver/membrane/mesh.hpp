#pragma once
// Triangulated cell membrane: a geodesic icosphere mapped onto the Evans–Fung shape,
// Eq. (7), and relaxed on that surface for even edge lengths (docs/model.md, "Shape and mesh"). The cell's
// axis is z (it lies flat), its centre at the origin; triangles are oriented outward.
#include <Eigen/Geometry>  // cross products
#include <array>
#include <string>
#include <vector>

#include "solver/common/types.hpp"
#include "solver/membrane/evans_fung.hpp"

namespace pcrit {

// Two triangles sharing the edge (a, b): (a, b, p) and (b, a, q), both outward.
struct DihedralQuad {
  int a, b, p, q;
};

struct MembraneMesh {
  Vec3List rest_vertices_m;
  std::vector<std::array<int, 3>> triangles;  // outward-oriented (counter-clockwise seen from outside)
  std::vector<std::array<int, 2>> edges;      // each undirected edge once, i < j
  std::vector<DihedralQuad> dihedrals;        // one per edge
  int frequency = 0;                          // geodesic frequency the mesh was built from
};

// Fills edges and dihedrals from the triangles. Throws InputError if the triangles are
// not a closed, consistently oriented 2-manifold (every directed edge exactly once).
void build_connectivity(MembraneMesh& mesh);

// Geodesic frequency whose mesh has mean edge ≈ target_edge_m on this shape (≥ 2).
int frequency_for_edge(const EvansFungShape& shape, double target_edge_m);

// The cell mesh at edge length ≈ target_edge_m (the particle spacing d).
MembraneMesh build_evans_fung_mesh(const EvansFungShape& shape, double target_edge_m);
// The same at an explicit geodesic frequency (10 n² + 2 vertices); relax_iterations = 0
// keeps the plain mapped icosphere.
MembraneMesh build_evans_fung_mesh_frequency(const EvansFungShape& shape, int frequency, int relax_iterations = 400);

struct MeshQuality {
  int vertices = 0, edges = 0, triangles = 0;
  double min_angle_deg = 0.0;
  double max_angle_deg = 0.0;
  double mean_edge_m = 0.0;
  double edge_cv = 0.0;  // standard deviation / mean of edge lengths
  double min_edge_m = 0.0, max_edge_m = 0.0;
};
MeshQuality mesh_quality(const MembraneMesh& mesh, const Vec3List& x);

struct TopologyReport {
  bool closed = false;                 // every edge in exactly two triangles
  bool manifold = false;               // the triangles around every vertex form one fan
  bool consistently_oriented = false;  // each directed edge appears once
  bool outward = false;                // signed volume > 0
  int euler_characteristic = 0;        // V − E + F (2 for a sphere)
  bool ok() const { return closed && manifold && consistently_oriented && outward && euler_characteristic == 2; }
  std::string describe() const;
};
TopologyReport check_topology(const MembraneMesh& mesh, const Vec3List& x);

// Enclosed volume (divergence theorem) and total area of the closed triangle mesh.
double mesh_volume_m3(const MembraneMesh& mesh, const Vec3List& x);
double mesh_area_m2(const MembraneMesh& mesh, const Vec3List& x);

}  // namespace pcrit
