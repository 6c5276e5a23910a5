// The arena: a room (a box seen from inside: floor, walls, ceiling) and textured box obstacles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lgmd/sim/vec.hpp"

namespace lgmd::sim {

/// A procedural surface texture, grey levels 0-255, cells of `cell` metres on each face.
struct Texture {
  enum class Kind : std::uint8_t { plain, checker, tiles, stripes };
  Kind kind = Kind::tiles;
  double cell = 0.25;      ///< m
  double low = 80.0;       ///< darkest grey
  double high = 180.0;     ///< brightest grey
  std::uint32_t seed = 1;  ///< tiles: which random pattern
};

/// "plain", "checker", "tiles", "stripes"; false if unknown.
bool parse_texture_kind(const std::string& name, Texture::Kind& out);
const char* texture_kind_name(Texture::Kind kind);

/// An axis-aligned box.
struct Box {
  Vec3 min{};
  Vec3 max{};
  Texture texture{};
};

struct Scene {
  Box room{};       ///< seen from inside; its texture covers the walls
  Texture floor{};  ///< the room's floor (z = room.min.z)
  Texture ceiling{Texture::Kind::plain, 1.0, 200.0, 200.0, 1};
  std::vector<Box> obstacles;  ///< seen from outside

  /// Distance from p to the surface of obstacle i (0 inside).
  [[nodiscard]] double obstacle_distance(std::size_t i, Vec3 p) const;
  /// Distance from p to the nearest wall or the ceiling (the floor is ground contact, not a crash).
  [[nodiscard]] double wall_distance(Vec3 p) const;
};

/// Distance from p to the surface of box b (0 inside).
double box_distance(const Box& b, Vec3 p);

}  // namespace lgmd::sim
