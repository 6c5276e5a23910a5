#include "lgmd/sim/scene.hpp"

#include <algorithm>
#include <cmath>

namespace lgmd::sim {

bool parse_texture_kind(const std::string& name, Texture::Kind& out) {
  if (name == "plain")
    out = Texture::Kind::plain;
  else if (name == "checker")
    out = Texture::Kind::checker;
  else if (name == "tiles")
    out = Texture::Kind::tiles;
  else if (name == "stripes")
    out = Texture::Kind::stripes;
  else
    return false;
  return true;
}

const char* texture_kind_name(Texture::Kind kind) {
  switch (kind) {
    case Texture::Kind::plain: return "plain";
    case Texture::Kind::checker: return "checker";
    case Texture::Kind::tiles: return "tiles";
    case Texture::Kind::stripes: return "stripes";
  }
  return "?";
}

double box_distance(const Box& b, Vec3 p) {
  const double dx = std::max({b.min.x - p.x, 0.0, p.x - b.max.x});
  const double dy = std::max({b.min.y - p.y, 0.0, p.y - b.max.y});
  const double dz = std::max({b.min.z - p.z, 0.0, p.z - b.max.z});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

double Scene::obstacle_distance(std::size_t i, Vec3 p) const {
  return box_distance(obstacles[i], p);
}

double Scene::wall_distance(Vec3 p) const {
  return std::min({p.x - room.min.x, room.max.x - p.x, p.y - room.min.y, room.max.y - p.y, room.max.z - p.z});
}

}  // namespace lgmd::sim
