// Terrain (boxes, planes, height fields, meshes), contact materials with the edge model of a board
// on snow, and the collision pass that turns touching pairs into contact joints in a fixed order.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "internal.h"
#include "simulation.h"

namespace airtime {
using namespace internal;

int Simulation::addStatic() {
  if (!world_ || finalized_) return fail("statics must be added between sim_begin and sim_finalize");
  if (statics_.size() >= SIM_MAX_STATICS) return fail("too many statics");
  Static s;
  const int kind = static_cast<int>(io[0]);
  if (kind == SIM_SHAPE_BOX) {
    if (!(io[1] > 0 && io[2] > 0 && io[3] > 0)) return fail("static box sides must be positive");
    s.geom = dCreateBox(space_, io[1], io[2], io[3]);
    dGeomSetPosition(s.geom, io[5], io[6], io[7]);
  } else if (kind == SIM_STATIC_PLANE) {
    s.geom = dCreatePlane(space_, io[1], io[2], io[3], io[4]);
  } else if (kind == SIM_STATIC_HEIGHTFIELD) {
    const double width = io[1], depth = io[2], thickness = io[10];
    const int columns = static_cast<int>(io[3]), rows = static_cast<int>(io[4]);
    if (!(width > 0 && depth > 0 && thickness > 0)) return fail("height field width, depth and thickness must be positive");
    if (columns < 2 || rows < 2 || static_cast<size_t>(columns) * rows > build_.size())
      return fail("height field needs 2 to " + std::to_string(SIM_BUILD_DOUBLES) + " samples, at least 2 a side");
    double lo = build_[0], hi = build_[0];
    for (int i = 0; i < columns * rows; ++i) {
      if (!std::isfinite(build_[i])) return fail("height field sample " + std::to_string(i) + " is not a number");
      lo = std::min(lo, build_[i]);
      hi = std::max(hi, build_[i]);
    }
    s.heights = dGeomHeightfieldDataCreate();
    // ODE's height field lies in its local XZ plane with heights along local Y, centred on its
    // position: sample (column c, row r) at x = -width/2 + c * width/(columns-1), likewise z. It
    // copies the samples, so the build buffer is free for the next static.
    dGeomHeightfieldDataBuildDouble(s.heights, build_.data(), 1, width, depth, columns, rows, 1.0, 0.0, thickness, 0);
    dGeomHeightfieldDataSetBounds(s.heights, lo - thickness, hi);
    s.geom = dCreateHeightfield(space_, s.heights, 1);
    dGeomSetPosition(s.geom, io[5], io[6], io[7]);
    // The grid of tops from the field's own triangles (two a cell of samples, as ODE draws them).
    std::vector<double> corners(3 * static_cast<size_t>(columns) * rows);
    std::vector<dTriIndex> cells;
    cells.reserve(6 * static_cast<size_t>(columns - 1) * (rows - 1));
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < columns; ++c) {
        double* v = &corners[3 * (static_cast<size_t>(r) * columns + c)];
        v[0] = -width / 2 + c * width / (columns - 1);
        v[1] = build_[static_cast<size_t>(r) * columns + c];
        v[2] = -depth / 2 + r * depth / (rows - 1);
        if (r > 0 && c > 0) {
          const dTriIndex a = static_cast<dTriIndex>((r - 1) * columns + c - 1), b = a + 1, d = static_cast<dTriIndex>(r * columns + c - 1), e = d + 1;
          cells.insert(cells.end(), {a, b, d, b, e, d});
        }
      }
    s.tops.build(corners, cells, &io[5]);
  } else if (kind == SIM_STATIC_MESH) {
    const int nv = static_cast<int>(io[1]), nt = static_cast<int>(io[2]);
    if (nv < 3 || nt < 1 || 3 * static_cast<size_t>(nv + nt) > build_.size())
      return fail("a mesh needs at least 3 vertices and 1 triangle, and fits " + std::to_string(SIM_BUILD_DOUBLES) + " numbers");
    s.vertices.assign(build_.begin(), build_.begin() + 3 * nv);
    for (double v : s.vertices)
      if (!std::isfinite(v)) return fail("a mesh vertex is not a number");
    s.triangles.resize(3 * static_cast<size_t>(nt));
    for (int i = 0; i < 3 * nt; ++i) {
      const double index = build_[3 * nv + i];
      if (!(index >= 0 && index < nv && index == std::floor(index)))
        return fail("mesh triangle " + std::to_string(i / 3) + " has a vertex index out of range");
      s.triangles[i] = static_cast<dTriIndex>(index);
    }
    // ODE (OPCODE) reads the vertices and indices in place, so the static keeps them.
    s.mesh = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildDouble(s.mesh, s.vertices.data(), 3 * sizeof(double), nv, s.triangles.data(), 3 * nt,
                                3 * sizeof(dTriIndex));
    s.geom = dCreateTriMesh(space_, s.mesh, nullptr, nullptr, nullptr);
    dGeomSetPosition(s.geom, io[5], io[6], io[7]);
    s.tops.build(s.vertices, s.triangles, &io[5]);
  } else {
    return fail("static shape must be a box, a plane, a height field or a mesh");
  }
  s.mu = io[8];
  s.surface = static_cast<int>(io[9]);
  if (s.surface < -1 || s.surface >= SIM_MAX_SURFACES) return fail("static surface out of range");
  dGeomSetCategoryBits(s.geom, kStaticCategory);
  dGeomSetCollideBits(s.geom, kCharacterCategory);
  dGeomSetData(s.geom, reinterpret_cast<void*>(static_cast<intptr_t>(-1 - static_cast<int>(statics_.size()))));
  // Moved, not copied: a mesh's vectors keep the buffers ODE points into.
  statics_.push_back(std::move(s));
  return static_cast<int>(statics_.size()) - 1;
}

int Simulation::addContactMaterial() {
  if (!world_ || finalized_) return fail("contact materials must be added between sim_begin and sim_finalize");
  const int material = static_cast<int>(io[0]), surface = static_cast<int>(io[1]);
  if (material < 0 || material >= SIM_MAX_MATERIALS || surface < 0 || surface >= SIM_MAX_SURFACES)
    return fail("contact material: material or surface out of range");
  ContactMaterial c;
  c.set = true;
  c.muAlong = io[2];
  c.muAcross = io[3];
  c.axis = {io[4], io[5], io[6]};
  c.softErp = io[7];
  c.softCfm = io[8];
  const double len = length(c.axis);
  if (!(c.muAlong >= 0 && c.muAcross >= 0)) return fail("contact material: friction must not be negative");
  if (!(std::fabs(len - 1) < 1e-6)) return fail("contact material: the axis must be a unit vector");
  if (!(c.softErp >= 0 && c.softErp <= 1 && c.softCfm >= 0)) return fail("contact material: soft ERP in [0, 1], CFM >= 0");
  materials_[material * SIM_MAX_SURFACES + surface] = c;
  return 0;
}

int Simulation::setContactEdge() {
  if (!world_ || finalized_) return fail("contact edges must be set between sim_begin and sim_finalize");
  const int material = static_cast<int>(io[0]), surface = static_cast<int>(io[1]);
  if (material < 0 || material >= SIM_MAX_MATERIALS || surface < 0 || surface >= SIM_MAX_SURFACES)
    return fail("contact edge: material or surface out of range");
  ContactMaterial& c = materials_[material * SIM_MAX_SURFACES + surface];
  if (!c.set) return fail("contact edge: add the contact material first");
  c.up = {io[2], io[3], io[4]};
  c.holdMu = io[5];
  c.blendFrom = io[6];
  c.blendTo = io[7];
  c.catchSlip = io[8];
  c.catchAngle = io[9];
  c.catchMu = io[10];
  if (!(std::fabs(length(c.up) - 1) < 1e-6) || std::fabs(dot(c.up, c.axis)) > 1e-6)
    return fail("contact edge: the up axis must be a unit vector across the material's axis");
  if (!(c.holdMu >= 0 && c.catchMu >= 0 && c.catchSlip >= 0 && c.catchAngle >= 0))
    return fail("contact edge: friction, slip and angle must not be negative");
  if (!(c.blendFrom >= 0 && c.blendTo > c.blendFrom)) return fail("contact edge: the blend needs 0 <= from < to");
  c.edged = true;
  anyEdge_ = true;
  return 0;
}

// dSpaceCollide reports candidate pairs in the order of the space's geom list, and that order
// depends on the history of which geoms moved when (a restored snapshot dirties them in another
// order than a step does). Contact rows reach the solver in creation order, so pairs are collected
// here and turned into contacts sorted by body index: the same state always gives the same rows.
void Simulation::nearCallback(void* data, dGeomID a, dGeomID b) {
  Simulation* sim = static_cast<Simulation*>(data);
  const intptr_t ia = reinterpret_cast<intptr_t>(dGeomGetData(a));
  const intptr_t ib = reinterpret_cast<intptr_t>(dGeomGetData(b));
  if (ia < 0 && ib < 0) return;  // two statics
  // Segments joined by a joint overlap at the joint by design: they never touch each other.
  if (ia >= 0 && ib >= 0 && (sim->jointed_[ia] >> ib & 1u)) return;
  if (sim->pairCount_ >= sim->pairs_.size()) return;  // cannot happen: sized for every pair at finalize
  // Canonical order within the pair: character bodies by index, then statics by index.
  const int ka = ia >= 0 ? static_cast<int>(ia) : SIM_MAX_BODIES + static_cast<int>(-1 - ia);
  const int kb = ib >= 0 ? static_cast<int>(ib) : SIM_MAX_BODIES + static_cast<int>(-1 - ib);
  sim->pairs_[sim->pairCount_++] = ka < kb ? Pair{ka, kb, a, b} : Pair{kb, ka, b, a};
}

// The edge model for one contact of an edged material (a board or ski on snow). Returns the
// direction friction holds along (fdir1) and sets mu across it:
// - flat, mu across is the material's (the board skids); rolled onto an edge by `blendFrom` to
//   `blendTo`, it rises smoothly to the hold value (a Coulomb mu of 1 could not hold a carve: the
//   hold stands in for a lateral constraint capped by the snow's shear strength);
// - on edge, the direction follows the sidecut: at a distance s along the board from its centre it
//   turns by s / (R cos(edge angle)) toward the lowered edge, so a rigid board that slips nowhere
//   turns on a radius of R cos(edge angle), as a pressed-in sidecut carves;
// - the board sliding sideways (its centre's velocity across it) toward the lowered edge (it
//   leads, and digs in) faster than `catchSlip` with
//   more than `catchAngle` of roll is a caught edge: mu across jumps to the catch value and stays
//   there while the edge is dug in, so the board pivots on that edge and throws the rider. The
//   first catch is recorded (sim_edge_ptr); while an edge is dug in the stabilizer is off, so the
//   fall is not propped up.
Vec3 Simulation::edgeContact(const ContactMaterial& m, int body, const dContactGeom& g, Vec3 n, Vec3 along, Vec3 up,
                             Vec3 alongInPlane, double& muAcross) {
  const Vec3 lateral = cross(n, alongInPlane);  // unit: both factors are unit and orthogonal
  const double roll = std::atan2(dot(up, lateral), dot(up, n));  // > 0: the +lateral edge is the lower
  const double angle = std::fabs(roll);
  const Vec3 low = roll >= 0 ? lateral : lateral * -1.0;  // toward the lowered edge
  // The board's own sideways slide, at its centre: a contact point's velocity would count the
  // nose and tail sweeping round a clean carve (yaw rate x lever, 1.5 m/s at 15 m/s) as slip.
  const double slip = dot(toVec(dBodyGetLinearVel(bodies_[body].id)), low);  // > 0: toward the lowered edge
  const double side = dot(low, cross(along, up)) >= 0 ? 1.0 : -1.0;  // which edge is down, in the body's terms
  double* out = edgeState_.out;
  if (!edgeSeen_) {
    edgeSeen_ = true;
    out[SIM_EDGE_ANGLE] = side * angle;  // low points to the +1 edge exactly when side is +1
    out[SIM_EDGE_SLIP] = side * slip;
  }
  const double pi = 3.14159265358979323846;
  // Once dug in, the edge stays in (it pins the board, so its slip falls to nothing) until the
  // board rolls back off it or slides away from it.
  const bool dug = out[SIM_EDGE_DUG] != 0;
  if (angle < 0.5 * pi && (dug ? angle > 0.5 * m.catchAngle && slip > -0.05 : angle > m.catchAngle && slip > m.catchSlip)) {
    muAcross = m.catchMu;
    if (!edgeCaught_) {
      edgeCaught_ = true;
      if (out[SIM_EDGE_CATCH_TIME] < 0) out[SIM_EDGE_CATCH_SIDE] = side;
    }
    return alongInPlane;
  }
  double w = std::max(0.0, std::min(1.0, (angle - m.blendFrom) / (m.blendTo - m.blendFrom)));
  w = w * w * (3 - 2 * w);
  muAcross = m.muAcross + w * (m.holdMu - m.muAcross);
  const double sidecut = bodies_[body].def.sidecut;
  if (!(sidecut > 0 && w > 0 && angle < 0.5 * pi)) return alongInPlane;
  const Vec3 centre = toVec(dBodyGetPosition(bodies_[body].id));
  const double s = dot(Vec3{g.pos[0], g.pos[1], g.pos[2]} - centre, along);
  const double turn = w * s / (sidecut * std::cos(angle));
  return alongInPlane * std::cos(turn) + low * std::sin(turn);
}

void TopGrid::build(const std::vector<double>& vertices, const std::vector<dTriIndex>& triangles, const double offset[3]) {
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (size_t v = 0; v < vertices.size(); v += 3)
    for (int k = 0; k < 2; ++k) {
      const double c = vertices[v + 2 * k] + offset[2 * k];  // x, then z
      lo[k] = std::min(lo[k], c);
      hi[k] = std::max(hi[k], c);
    }
  x0 = lo[0];
  z0 = lo[1];
  nx = static_cast<int>(std::floor((hi[0] - lo[0]) / kCell)) + 1;
  nz = static_cast<int>(std::floor((hi[1] - lo[1]) / kCell)) + 1;
  top.assign(static_cast<size_t>(nx) * nz, -INFINITY);
  for (size_t t = 0; t < triangles.size(); t += 3) {
    double tlo[2] = {INFINITY, INFINITY}, thi[2] = {-INFINITY, -INFINITY}, y = -INFINITY;
    for (int corner = 0; corner < 3; ++corner) {
      const double* p = &vertices[3 * static_cast<size_t>(triangles[t + corner])];
      y = std::max(y, p[1] + offset[1]);
      for (int k = 0; k < 2; ++k) {
        tlo[k] = std::min(tlo[k], p[2 * k] + offset[2 * k]);
        thi[k] = std::max(thi[k], p[2 * k] + offset[2 * k]);
      }
    }
    for (int i = firstCell(tlo[0], x0), i1 = lastCell(thi[0], x0, nx); i <= i1; ++i)
      for (int j = firstCell(tlo[1], z0), j1 = lastCell(thi[1], z0, nz); j <= j1; ++j)
        top[static_cast<size_t>(i) * nz + j] = std::max(top[static_cast<size_t>(i) * nz + j], y);
  }
}

bool TopGrid::below(const dReal aabb[6]) const {
  if (!std::isfinite(aabb[0] + aabb[1] + aabb[2] + aabb[4] + aabb[5])) return false;  // a blow-up: let ODE see it
  // Cells past the grid hold no triangle; a box reaching past it is tested over the cells it covers.
  for (int i = firstCell(aabb[0], x0), i1 = lastCell(aabb[1], x0, nx); i <= i1; ++i)
    for (int j = firstCell(aabb[4], z0), j1 = lastCell(aabb[5], z0, nz); j <= j1; ++j)
      if (top[static_cast<size_t>(i) * nz + j] >= aabb[2]) return false;
  return true;
}

void Simulation::collide() {
  pairCount_ = 0;
  probeContacts_ = 0;
  edgeSeen_ = false;
  edgeCaught_ = false;
  dSpaceCollide(space_, this, &Simulation::nearCallback);
  std::sort(pairs_.begin(), pairs_.begin() + pairCount_,
            [](const Pair& x, const Pair& y) { return x.first != y.first ? x.first < y.first : x.second < y.second; });
  for (size_t p = 0; p < pairCount_; ++p) {
    const Pair& pair = pairs_[p];
    const bool self = pair.second < SIM_MAX_BODIES;  // the first is always a body
    const Static* st = self ? nullptr : &statics_[pair.second - SIM_MAX_BODIES];
    if (st && st->tops.nx > 0) {
      dReal aabb[6];
      dGeomGetAABB(pair.geomA, aabb);
      if (st->tops.below(aabb)) continue;
    }
    dContactGeom geoms[kMaxContactsPerPair];
    const int n = dCollide(pair.geomA, pair.geomB, kMaxContactsPerPair, geoms, sizeof(dContactGeom));
    if (n <= 0) continue;
    const dBodyID bodyA = bodies_[pair.first].id;
    const dBodyID bodyB = self ? bodies_[pair.second].id : nullptr;
    double mu, erp, cfm;
    const ContactMaterial* material = nullptr;
    if (self) {
      mu = self_.mu;
      erp = self_.softErp;
      cfm = self_.softCfm;
    } else {
      // Touch flags record contact with the surroundings only (the judges read them).
      bodies_[pair.first].touching = true;
      const int row = bodies_[pair.first].def.material;
      if (row >= 0 && st->surface >= 0 && materials_[row * SIM_MAX_SURFACES + st->surface].set)
        material = &materials_[row * SIM_MAX_SURFACES + st->surface];
      mu = material ? material->muAcross : st->mu;
      if (touchdown_.enabled && (touchdown_.landing >> pair.first & 1u))
        for (int i = 0; i < n; ++i) {
          // ODE's normal points from the second geom (the static) into the first: up, out of the ground.
          touchdownState_.normal[0] += geoms[i].normal[0];
          touchdownState_.normal[1] += geoms[i].normal[1];
          touchdownState_.normal[2] += geoms[i].normal[2];
        }
      erp = material ? material->softErp : contactErp_;
      cfm = material ? material->softCfm : contactCfm_;
    }
    // An anisotropic material's axis in the world (its direction in each contact plane follows).
    Vec3 along, up;
    if (material) {
      const dReal* R = dBodyGetRotation(bodyA);
      const auto toWorld = [R](Vec3 a) {
        return Vec3{R[0] * a.x + R[1] * a.y + R[2] * a.z, R[4] * a.x + R[5] * a.y + R[6] * a.z,
                    R[8] * a.x + R[9] * a.y + R[10] * a.z};
      };
      along = toWorld(material->axis);
      if (material->edged) up = toWorld(material->up);
    }
    for (int i = 0; i < n; ++i) {
      dContact c;
      std::memset(&c, 0, sizeof(c));
      c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c.surface.mu = mu;
      c.surface.soft_erp = erp;
      c.surface.soft_cfm = cfm;
      if (material) {
        // mu along the axis projected into the contact plane, mu2 across it. With the axis along
        // the normal (a ski on its tip) there is no "along": the across value holds both ways.
        const Vec3 normal{geoms[i].normal[0], geoms[i].normal[1], geoms[i].normal[2]};
        const Vec3 inPlane = along - normal * dot(along, normal);
        const double len = length(inPlane);
        if (len > 1e-6) {
          c.surface.mode |= dContactMu2 | dContactFDir1;
          c.surface.mu = material->muAlong;
          c.surface.mu2 = material->muAcross;
          Vec3 dir{inPlane.x / len, inPlane.y / len, inPlane.z / len};  // divided, as before the edge model: the same bits
          if (material->edged) dir = edgeContact(*material, pair.first, geoms[i], normal, along, up, dir, c.surface.mu2);
          c.fdir1[0] = dir.x;
          c.fdir1[1] = dir.y;
          c.fdir1[2] = dir.z;
        }
      }
      c.geom = geoms[i];
      dJointID joint = dJointCreateContact(world_, contacts_, &c);
      dJointAttach(joint, bodyA, bodyB);
      if (probeOn_ && !self) probeContact(pair.first, geoms[i], joint);
    }
  }
}

}  // namespace airtime
