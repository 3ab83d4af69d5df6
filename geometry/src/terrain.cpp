// SPDX-License-Identifier: MIT
// The only translation unit that sees OctoMap (STYLE.md §7).
#include "deroa/geometry/terrain.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <streambuf>

#include <octomap/OcTree.h>

#include "deroa/geometry/atomic_file.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"

namespace deroa::geometry {

namespace {

// OctoMap 1.9 uses 16-bit keys centred on 0: coordinates index −32768 … 32767 voxels.
constexpr int kKeyCentre = 32768;
constexpr int kMaxVoxelsPerAxis = 65536;
constexpr int kNoColumn = INT_MIN;

// OctoMap reports problems and progress on std::cerr / std::cout; a library must not print
// (STYLE.md §9), so its calls run with both silenced. Not thread-safe, like the streams.
class SilencedCerr {
 public:
  SilencedCerr() : old_(std::cerr.rdbuf(&null_)), old_out_(std::cout.rdbuf(&null_)) {}
  ~SilencedCerr() {
    std::cerr.rdbuf(old_);
    std::cout.rdbuf(old_out_);
  }
  SilencedCerr(const SilencedCerr&) = delete;
  SilencedCerr& operator=(const SilencedCerr&) = delete;

 private:
  struct NullBuffer : std::streambuf {
    int overflow(int c) override { return c; }
  } null_;
  std::streambuf* old_;
  std::streambuf* old_out_;
};

std::string fmtBytes(double b) {
  std::ostringstream s;
  s.precision(3);
  if (b >= 1024.0 * 1024.0 * 1024.0) {
    s << b / (1024.0 * 1024.0 * 1024.0) << " GiB";
  } else {
    s << b / (1024.0 * 1024.0) << " MiB";
  }
  return s.str();
}

// Occupied voxel range [floor, top] (z indices) of each column, row-major; kNoColumn = none.
struct Columns {
  int rows = 0;
  int cols = 0;
  std::vector<int> top;
  std::vector<int> floor;
  std::int64_t voxels = 0;
  int min_floor = INT_MAX;
  int max_top = INT_MIN;
};

Columns columnsOf(const cv::Mat_<float>& h, double s) {
  Columns out;
  out.rows = h.rows;
  out.cols = h.cols;
  const std::size_t n = static_cast<std::size_t>(h.rows) * static_cast<std::size_t>(h.cols);
  out.top.assign(n, kNoColumn);
  out.floor.assign(n, kNoColumn);
  for (int r = 0; r < h.rows; ++r) {
    for (int c = 0; c < h.cols; ++c) {
      const float v = h(r, c);
      if (std::isfinite(v)) {
        // Voxel kz is solid when its centre (kz + ½)·s lies below the ground h.
        const double t = std::ceil(static_cast<double>(v) / s - 0.5) - 1.0;
        out.top[static_cast<std::size_t>(r) * static_cast<std::size_t>(h.cols) +
                static_cast<std::size_t>(c)] =
            static_cast<int>(std::clamp(t, -kKeyCentre + 1.0, kKeyCentre - 2.0));
      }
    }
  }
  for (int r = 0; r < h.rows; ++r) {
    for (int c = 0; c < h.cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * static_cast<std::size_t>(h.cols) +
                            static_cast<std::size_t>(c);
      const int t = out.top[i];
      if (t == kNoColumn) {
        continue;
      }
      int f = t;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int rr = r + dr;
          const int cc = c + dc;
          if (rr < 0 || rr >= h.rows || cc < 0 || cc >= h.cols) {
            continue;
          }
          const int tn = out.top[static_cast<std::size_t>(rr) * static_cast<std::size_t>(h.cols) +
                                 static_cast<std::size_t>(cc)];
          if (tn != kNoColumn) {
            f = std::min(f, tn);
          }
        }
      }
      out.floor[i] = f;
      out.voxels += t - f + 1;
      out.min_floor = std::min(out.min_floor, f);
      out.max_top = std::max(out.max_top, t);
    }
  }
  return out;
}

// Peak memory of an unpruned OcTree holding `voxels` leaves: OctoMap allocates a 16-byte node per
// leaf and, per inner node, a node plus an 8-pointer child array. A surface-like set has about
// one inner node per two leaves on the lowest levels and a geometric tail above; 0.6 inner nodes
// per leaf is an upper estimate (checked against OcTree::memoryUsage in the tests).
std::int64_t memoryFor(std::int64_t voxels) {
  constexpr double kNode = sizeof(octomap::OcTreeNode);
  constexpr double kInner = sizeof(octomap::OcTreeNode) + 8 * sizeof(void*);
  return static_cast<std::int64_t>(static_cast<double>(voxels) * (kNode + 0.6 * kInner)) + 4096;
}

cv::Mat_<float> withBuildings(const Raster<float>& heights, const std::vector<Building>& buildings,
                              const std::string& source) {
  cv::Mat_<float> h = heights.mat().clone();
  if (buildings.empty()) {
    return h;
  }
  const GridSpec& spec = heights.spec();
  cv::Mat_<float> extra(h.rows, h.cols, 0.0F);
  for (std::size_t b = 0; b < buildings.size(); ++b) {
    const Building& bld = buildings[b];
    if (!(std::isfinite(bld.height_m) && bld.height_m > 0.0)) {
      throw InputError(source, "building " + std::to_string(b) + " has height " +
                                   formatNumber(bld.height_m) + " m; heights must be > 0");
    }
    double x0 = std::numeric_limits<double>::infinity();
    double x1 = -x0;
    double y0 = x0;
    double y1 = -x0;
    for (const auto& p : bld.footprint.outer) {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
    const int c0 =
        std::max(0, static_cast<int>(std::floor((x0 - spec.minX()) / spec.cell_size)) - 1);
    const int c1 = std::min(spec.cols - 1,
                            static_cast<int>(std::floor((x1 - spec.minX()) / spec.cell_size)) + 1);
    const int r0 =
        std::max(0, static_cast<int>(std::floor((spec.maxY() - y1) / spec.cell_size)) - 1);
    const int r1 = std::min(spec.rows - 1,
                            static_cast<int>(std::floor((spec.maxY() - y0) / spec.cell_size)) + 1);
    if (c0 > c1 || r0 > r1) {
      continue;  // outside the terrain grid
    }
    GridSpec sub = spec;
    sub.origin = {spec.minX() + c0 * spec.cell_size, spec.maxY() - r0 * spec.cell_size};
    sub.cols = c1 - c0 + 1;
    sub.rows = r1 - r0 + 1;
    const Raster<std::uint8_t> mask = rasterizePolygons(sub, {bld.footprint});
    for (int r = 0; r < sub.rows; ++r) {
      for (int c = 0; c < sub.cols; ++c) {
        if (mask(r, c) != 0) {
          float& e = extra(r0 + r, c0 + c);
          e = std::max(e, static_cast<float>(bld.height_m));
        }
      }
    }
  }
  h += extra;
  return h;
}

}  // namespace

struct TerrainModel::Impl {
  std::unique_ptr<octomap::OcTree> tree;
  TerrainGeoref georef;
  double min_z = 0.0;
  double max_z = 0.0;

  octomap::point3d local(const Eigen::Vector3d& w) const {
    return {static_cast<float>(w.x() - georef.origin.x()),
            static_cast<float>(w.y() - georef.origin.y()), static_cast<float>(w.z())};
  }

  bool occupied(const octomap::OcTreeKey& key) const {
    const octomap::OcTreeNode* node = tree->search(key);
    return node != nullptr && tree->isNodeOccupied(node);
  }

  // Highest voxel top per tile of kTile × kTile columns (local column indices from ix0, iy0):
  // a ray only needs walking below the highest top of the tiles its bounding box meets.
  static constexpr int kTileShift = 3;
  int ix0 = 0;
  int iy0 = 0;
  int tiles_x = 0;
  int tiles_y = 0;
  std::vector<float> tile_top;

  // Calls f(key, depth) for every occupied leaf: the nodes tree->begin_leafs() visits (in
  // another order), without the iterator's stack of node copies (10× faster on big trees).
  template <typename F>
  void forEachOccupiedLeaf(const octomap::OcTreeNode* node, const octomap::OcTreeKey& key,
                           unsigned depth, F& f) const {
    if (depth < tree->getTreeDepth() && tree->nodeHasChildren(node)) {
      // The iterator's child keys: the parent key ± half the parent's extent in keys.
      const auto offset = static_cast<octomap::key_type>(kKeyCentre >> (depth + 1));
      for (unsigned i = 0; i < 8; ++i) {
        if (tree->nodeChildExists(node, i)) {
          octomap::OcTreeKey child;
          octomap::computeChildKey(i, offset, key, child);
          forEachOccupiedLeaf(tree->getNodeChild(node, i), child, depth + 1, f);
        }
      }
    } else if (tree->isNodeOccupied(node)) {
      f(key, depth);
    }
  }

  void buildTiles() {
    tile_top.clear();
    tiles_x = tiles_y = 0;
    if (!tree || tree->size() == 0) {
      return;
    }
    const double res = tree->getResolution();
    struct Box {
      int x0, x1, y0, y1;
      float top;
    };
    auto boxOf = [&](const octomap::OcTreeKey& key, unsigned depth) {
      const octomap::point3d c = tree->keyToCoord(key, depth);
      const double h = 0.5 * tree->getNodeSize(depth);
      return Box{static_cast<int>(std::lround((c.x() - h) / res)),
                 static_cast<int>(std::lround((c.x() + h) / res)) - 1,
                 static_cast<int>(std::lround((c.y() - h) / res)),
                 static_cast<int>(std::lround((c.y() + h) / res)) - 1,
                 static_cast<float>(c.z() + h)};
    };
    const octomap::OcTreeKey root(kKeyCentre, kKeyCentre, kKeyCentre);
    // Two walks over the leaves, the first for the extent of the tile grid, rather than a list
    // of millions of boxes.
    int xmin = INT_MAX, xmax = INT_MIN, ymin = INT_MAX, ymax = INT_MIN;
    auto extend = [&](const octomap::OcTreeKey& key, unsigned depth) {
      const Box b = boxOf(key, depth);
      xmin = std::min(xmin, b.x0);
      xmax = std::max(xmax, b.x1);
      ymin = std::min(ymin, b.y0);
      ymax = std::max(ymax, b.y1);
    };
    forEachOccupiedLeaf(tree->getRoot(), root, 0, extend);
    if (xmin > xmax) {
      return;  // no occupied leaf
    }
    ix0 = xmin;
    iy0 = ymin;
    tiles_x = ((xmax - xmin) >> kTileShift) + 1;
    tiles_y = ((ymax - ymin) >> kTileShift) + 1;
    tile_top.assign(static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y),
                    -std::numeric_limits<float>::infinity());
    auto raise = [&](const octomap::OcTreeKey& key, unsigned depth) {
      const Box b = boxOf(key, depth);
      for (int ty = (b.y0 - iy0) >> kTileShift; ty <= (b.y1 - iy0) >> kTileShift; ++ty) {
        for (int tx = (b.x0 - ix0) >> kTileShift; tx <= (b.x1 - ix0) >> kTileShift; ++tx) {
          float& t = tile_top[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x) +
                              static_cast<std::size_t>(tx)];
          t = std::max(t, b.top);
        }
      }
    };
    forEachOccupiedLeaf(tree->getRoot(), root, 0, raise);
  }

  // Highest voxel top [m] over the tiles meeting the box of local x, y [m].
  double topIn(double x0, double x1, double y0, double y1) const {
    const double res = tree->getResolution();
    const int tx0 = std::max(0, (static_cast<int>(std::floor(x0 / res)) - ix0) >> kTileShift);
    const int tx1 =
        std::min(tiles_x - 1, (static_cast<int>(std::floor(x1 / res)) - ix0) >> kTileShift);
    const int ty0 = std::max(0, (static_cast<int>(std::floor(y0 / res)) - iy0) >> kTileShift);
    const int ty1 =
        std::min(tiles_y - 1, (static_cast<int>(std::floor(y1 / res)) - iy0) >> kTileShift);
    float top = -std::numeric_limits<float>::infinity();
    for (int ty = ty0; ty <= ty1; ++ty) {
      for (int tx = tx0; tx <= tx1; ++tx) {
        top = std::max(top,
                       tile_top[static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x) +
                                static_cast<std::size_t>(tx)]);
      }
    }
    return top;
  }
};

TerrainModel::TerrainModel() : impl_(std::make_unique<Impl>()) {}
TerrainModel::~TerrainModel() = default;
TerrainModel::TerrainModel(TerrainModel&&) noexcept = default;
TerrainModel& TerrainModel::operator=(TerrainModel&&) noexcept = default;

TerrainEstimate TerrainModel::estimate(const Raster<float>& heights) {
  const Columns cols = columnsOf(heights.mat(), heights.spec().cell_size);
  return {cols.voxels, memoryFor(cols.voxels)};
}

std::int64_t TerrainModel::memoryForVoxels(std::int64_t voxels) {
  return memoryFor(voxels);
}

TerrainModel TerrainModel::build(const Raster<float>& heights,
                                 const std::vector<Building>& buildings,
                                 std::int64_t max_memory_bytes, const std::string& source) {
  const GridSpec& spec = heights.spec();
  const double s = spec.cell_size;
  if (!(s > 0.0) || spec.rows <= 0 || spec.cols <= 0) {
    throw InputError(source, "terrain grid is empty or has no cell size");
  }
  if (spec.rows >= kMaxVoxelsPerAxis || spec.cols >= kMaxVoxelsPerAxis) {
    throw InputError(source, "terrain grid of " + std::to_string(spec.rows) + " x " +
                                 std::to_string(spec.cols) + " voxels exceeds OctoMap's " +
                                 std::to_string(kMaxVoxelsPerAxis - 1) +
                                 " per axis; use a coarser terrain resolution_m");
  }
  const cv::Mat_<float> h = withBuildings(heights, buildings, source);
  const Columns columns = columnsOf(h, s);
  if (columns.voxels == 0) {
    throw InputError(source, "no valid elevation inside the terrain grid");
  }
  const std::int64_t bytes = memoryFor(columns.voxels);
  if (bytes > max_memory_bytes) {
    throw InputError(source, "the terrain model at resolution_m " + formatNumber(s) +
                                 " would hold " + std::to_string(columns.voxels) +
                                 " voxels, about " + fmtBytes(static_cast<double>(bytes)) +
                                 ", over the budget of " +
                                 fmtBytes(static_cast<double>(max_memory_bytes)) +
                                 " (terrain.max_memory_mb); use a coarser terrain.resolution_m");
  }

  TerrainModel model;
  Impl& m = *model.impl_;
  const int half_cols = spec.cols / 2;
  const int half_rows = spec.rows / 2;
  m.georef.origin = {spec.minX() + half_cols * s, spec.maxY() - half_rows * s};
  m.georef.resolution_m = s;
  m.georef.extent = {spec.minX(), spec.minY(), spec.maxX(), spec.maxY()};
  m.georef.crs_wkt = spec.crs_wkt;
  m.tree = std::make_unique<octomap::OcTree>(s);
  const float occupied = m.tree->getClampingThresMaxLog();
  {
    SilencedCerr quiet;
    for (int r = 0; r < spec.rows; ++r) {
      // Row r spans world y ∈ [maxY − (r+1)·s, maxY − r·s) = local ky = half_rows − r − 1.
      const auto ky = static_cast<octomap::key_type>(kKeyCentre + half_rows - r - 1);
      for (int c = 0; c < spec.cols; ++c) {
        const std::size_t i = static_cast<std::size_t>(r) * static_cast<std::size_t>(spec.cols) +
                              static_cast<std::size_t>(c);
        if (columns.top[i] == kNoColumn) {
          continue;
        }
        const auto kx = static_cast<octomap::key_type>(kKeyCentre + c - half_cols);
        for (int kz = columns.floor[i]; kz <= columns.top[i]; ++kz) {
          const octomap::OcTreeKey key(kx, ky, static_cast<octomap::key_type>(kKeyCentre + kz));
          m.tree->setNodeValue(key, occupied, true);
        }
      }
    }
    m.tree->updateInnerOccupancy();
    m.tree->prune();
  }
  m.min_z = columns.min_floor * s;
  m.max_z = (columns.max_top + 1) * s;
  m.buildTiles();
  return model;
}

bool TerrainModel::isVisible(const Eigen::Vector3d& eye,
                             const Eigen::Vector3d& ground_point) const {
  const Impl& m = *impl_;
  if (!m.tree || m.tree->size() == 0) {
    return true;
  }
  const double s = m.georef.resolution_m;
  // Map cell centres often fall on voxel faces (e.g. 100 m cells over 50 m voxels), and a ray
  // running exactly along a face would see one side or the other by float rounding. A fixed
  // nudge of 10⁻⁴ voxel off the lattice makes the choice deterministic (always the +x/+y side).
  const Eigen::Vector3d nudge(1e-4 * s, 1.3e-4 * s, 0.0);
  octomap::point3d a = m.local(eye + nudge);
  octomap::point3d b = m.local(ground_point + nudge + Eigen::Vector3d(0.0, 0.0, 0.5 * s + 1e-3));
  // Nothing in the segment's bounding box rises above `top`.
  const double top = m.topIn(std::min(a.x(), b.x()), std::max(a.x(), b.x()), std::min(a.y(), b.y()),
                             std::max(a.y(), b.y())) +
                     1e-3;
  if (a.z() > top && b.z() > top) {
    return true;  // the whole segment passes above every voxel near it
  }
  octomap::OcTreeKey key;
  if (!m.tree->coordToKeyChecked(a, key)) {
    return true;  // outside OctoMap's key range: no terrain there
  }
  if (m.occupied(key)) {
    return false;  // an eye inside the terrain sees nothing
  }
  if (a.z() > top) {
    // Nothing lies above `top`: start the walk where the segment comes down to it.
    const double t = (a.z() - top) / (a.z() - b.z());
    a = a + (b - a) * static_cast<float>(t);
  }
  thread_local octomap::KeyRay ray;  // its constructor reserves 100 000 keys: reuse it
  if (!m.tree->computeRayKeys(a, b, ray)) {
    return true;
  }
  for (const octomap::OcTreeKey& k : ray) {
    if (m.occupied(k)) {
      return false;
    }
  }
  return !(m.tree->coordToKeyChecked(b, key) && m.occupied(key));
}

std::optional<double> TerrainModel::surfaceHeight(const Eigen::Vector2d& xy) const {
  const Impl& m = *impl_;
  if (!m.tree || m.tree->size() == 0) {
    return std::nullopt;
  }
  const double s = m.georef.resolution_m;
  const int kz_top = static_cast<int>(std::lround(m.max_z / s)) - 1;
  const int kz_low = static_cast<int>(std::lround(m.min_z / s));
  octomap::OcTreeKey key;
  if (!m.tree->coordToKeyChecked(m.local({xy.x(), xy.y(), 0.0}), key)) {
    return std::nullopt;
  }
  for (int kz = kz_top; kz >= kz_low; --kz) {
    key[2] = static_cast<octomap::key_type>(kKeyCentre + kz);
    if (m.occupied(key)) {
      return (kz + 1) * s;
    }
  }
  return std::nullopt;
}

void TerrainModel::save(const std::filesystem::path& bt) const {
  const Impl& m = *impl_;
  if (!m.tree) {
    throw Error(bt.string() + ": no terrain model to write");
  }
  writeAtomically(bt, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    // OcTree::writeBinaryConst's header and data, written here because the library's build
    // prints progress with fprintf(stderr); the resolution gets all its digits.
    out << "# Octomap OcTree binary file\n# written by deroa (georeference in manifest.json)\n"
        << "id " << m.tree->getTreeType() << "\n"
        << "size " << m.tree->size() << "\n";
    out.precision(17);
    out << "res " << m.tree->getResolution() << "\ndata\n";
    if (m.tree->getRoot() != nullptr) {
      m.tree->writeBinaryNode(out, m.tree->getRoot());
    }
    out.close();
    if (!out) {
      throw Error(bt.string() + ": cannot write the terrain model (" + std::strerror(errno) + ")");
    }
  });
}

TerrainModel TerrainModel::load(const std::filesystem::path& bt, const TerrainGeoref& georef) {
  const std::string name = bt.string();
  if (!(georef.resolution_m > 0.0)) {
    throw InputError(name, "terrain georeference has no resolution_m");
  }
  std::ifstream in(bt, std::ios::binary);
  if (!in) {
    throw InputError(name, "cannot open the terrain model (missing or unreadable)");
  }
  TerrainModel model;
  Impl& m = *model.impl_;
  m.tree = std::make_unique<octomap::OcTree>(georef.resolution_m);
  {
    SilencedCerr quiet;
    if (!m.tree->readBinary(in)) {
      throw InputError(name, "is not an OctoMap binary tree (.bt) or is damaged");
    }
  }
  const double res = m.tree->getResolution();
  if (std::abs(res - georef.resolution_m) > 1e-9 * georef.resolution_m) {
    throw InputError(name, "has resolution " + formatNumber(res) + " m but the manifest says " +
                               formatNumber(georef.resolution_m) + " m");
  }
  m.georef = georef;
  if (m.tree->size() > 0) {
    double x0 = 0;
    double y0 = 0;
    double z0 = 0;
    double x1 = 0;
    double y1 = 0;
    double z1 = 0;
    m.tree->getMetricMin(x0, y0, z0);
    m.tree->getMetricMax(x1, y1, z1);
    m.min_z = std::round(z0 / res) * res;
    m.max_z = std::round(z1 / res) * res;
  }
  m.buildTiles();
  return model;
}

const TerrainGeoref& TerrainModel::georef() const {
  return impl_->georef;
}
std::size_t TerrainModel::nodeCount() const {
  return impl_->tree ? impl_->tree->size() : 0;
}
std::size_t TerrainModel::memoryBytes() const {
  return impl_->tree ? impl_->tree->memoryUsage() : 0;
}
double TerrainModel::minZ() const {
  return impl_->min_z;
}
double TerrainModel::maxZ() const {
  return impl_->max_z;
}
bool TerrainModel::empty() const {
  return !impl_->tree || impl_->tree->size() == 0;
}

}  // namespace deroa::geometry
