#pragma once
// A sparse, unbounded 2D grid of T stored in 64 x 64 tiles allocated on first write, with a
// one-entry tile cache (queries come in spatially coherent runs: edge walks, frontier windows,
// rays). Cells never written read as a default T. Not thread-safe, not even for reads (the cache).

#include <cstdint>
#include <memory>
#include <unordered_map>

namespace fpas::planner {

/// Integer cell coordinates: floor(x / resolution), floor(y / resolution). Identical to OctoMap's
/// key minus its 2^15 offset, so a grid cell is exactly one voxel column.
struct CellIndex {
  std::int32_t x = 0;
  std::int32_t y = 0;
  friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

template <class T>
class TiledGrid {
 public:
  /// The cell, or nullptr when its tile was never written.
  const T* Find(const CellIndex& index) const {
    const Tile* tile = FindTile(index);
    return tile == nullptr ? nullptr : &tile->cells[Offset(index)];
  }
  /// The cell, allocating its tile (cells default-constructed) when needed.
  T& Mutable(const CellIndex& index) {
    const std::uint64_t key = TileKey(index);
    if (cached_tile_ == nullptr || key != cached_key_) {  // ~0 is a valid key: tile (-1, -1)
      auto& tile = tiles_[key];
      if (!tile) tile = std::make_unique<Tile>();
      cached_key_ = key;
      cached_tile_ = tile.get();
    }
    return cached_tile_->cells[Offset(index)];
  }
  std::size_t TileCount() const { return tiles_.size(); }
  /// Calls f(index, cell) for every cell of every allocated tile (tile order unspecified).
  template <class F>
  void ForEachCell(F&& f) const {
    for (const auto& [key, tile] : tiles_) {
      const auto tx = static_cast<std::int32_t>(static_cast<std::uint32_t>(key >> 32));
      const auto ty = static_cast<std::int32_t>(static_cast<std::uint32_t>(key & 0xFFFFFFFFU));
      for (int i = 0; i < kTileSize * kTileSize; ++i) {
        f(CellIndex{tx * kTileSize + (i & (kTileSize - 1)), ty * kTileSize + (i >> kTileBits)}, tile->cells[i]);
      }
    }
  }

 private:
  static constexpr int kTileBits = 6;
  static constexpr int kTileSize = 1 << kTileBits;
  struct Tile {
    T cells[kTileSize * kTileSize];
  };
  static std::uint64_t TileKey(const CellIndex& index) {
    // Arithmetic shifts: floor division for negative indices too.
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(index.x >> kTileBits)) << 32) |
           static_cast<std::uint32_t>(index.y >> kTileBits);
  }
  static int Offset(const CellIndex& index) {
    return (index.y & (kTileSize - 1)) * kTileSize + (index.x & (kTileSize - 1));
  }
  const Tile* FindTile(const CellIndex& index) const {
    const std::uint64_t key = TileKey(index);
    if (cached_tile_ == nullptr || key != cached_key_) {
      auto it = tiles_.find(key);
      if (it == tiles_.end()) return nullptr;
      cached_key_ = key;
      cached_tile_ = it->second.get();
    }
    return cached_tile_;
  }

  std::unordered_map<std::uint64_t, std::unique_ptr<Tile>> tiles_;
  mutable std::uint64_t cached_key_ = 0;
  mutable Tile* cached_tile_ = nullptr;
};

}  // namespace fpas::planner
