#include "rao/connection_table.hpp"

#include <cstdint>

namespace hydrobem::rao {
namespace {

// A body named in a connection: its name or its 1-based number.
std::size_t body_index(const TomlReader& r, const toml::node& node, const std::string& key,
                       const std::vector<std::string>& names) {
  if (const auto number = node.value_exact<int64_t>()) {
    if (*number >= 1 && static_cast<std::size_t>(*number) <= names.size()) {
      return static_cast<std::size_t>(*number - 1);
    }
    r.fail(node, key, "body " + std::to_string(*number) + " does not exist (there are " +
                          std::to_string(names.size()) + ")");
  }
  if (const auto name = node.value_exact<std::string>()) {
    for (std::size_t b = 0; b < names.size(); ++b) {
      if (names[b] == *name) return b;
    }
    r.fail(node, key, "no body is named \"" + *name + "\"");
  }
  r.fail(node, key, "names a body by its name or its 1-based number");
}

}  // namespace

std::vector<BodyConnection> read_connections(const TomlReader& r, const toml::table& root,
                                             const std::vector<std::string>& body_names) {
  const std::vector<const toml::table*> tables = r.tables(root, "", "connections");
  if (!tables.empty() && body_names.size() < 2) {
    r.fail(*tables.front(), "connections", "join bodies given as [[bodies]] (two or more)");
  }
  std::vector<BodyConnection> connections;
  for (std::size_t c = 0; c < tables.size(); ++c) {
    const toml::table& t = *tables[c];
    const std::string key = "connections[" + std::to_string(c + 1) + "]";
    r.only_keys(t, key, {"bodies", "points", "axis", "stiffness", "damping"});
    BodyConnection connection;
    const toml::node* bodies = t.get("bodies");
    const toml::array* pair = bodies ? bodies->as_array() : nullptr;
    if (!pair || pair->size() != 2) {
      r.fail(bodies ? *bodies : t, key + ".bodies", "is required: the two bodies it joins, [a, b]");
    }
    connection.body_a = body_index(r, *pair->get(0), key + ".bodies", body_names);
    connection.body_b = body_index(r, *pair->get(1), key + ".bodies", body_names);
    const auto points = r.matrix(t, key, "points", 2, 3);
    if (!points) r.fail(t, key + ".points", "is required: [[x, y, z], [x, y, z]], one point per body");
    connection.point_a = points->row(0).transpose();
    connection.point_b = points->row(1).transpose();
    if (const auto axis = r.vector<3>(t, key, "axis")) connection.axis = *axis;
    connection.stiffness = r.number(t, key, "stiffness").value_or(0.0);
    connection.damping = r.number(t, key, "damping").value_or(0.0);
    r.checked(t, key, [&] { connection.validate(body_names.size()); });
    connections.push_back(connection);
  }
  return connections;
}

}  // namespace hydrobem::rao
