// The case file's `solver:` section as the Teuchos parameter list the linear-solver facade reads.
#include "core/linear_solver.hpp"

#include "core/linear_solver_options.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>
#include <nlohmann/json.hpp>

namespace fsilab {
namespace {

using linear_solver::fail;
using Teuchos::ParameterList;

template <typename T>
Teuchos::Array<T> array_of(const nlohmann::json& values) {
  Teuchos::Array<T> out;
  for (const auto& v : values) out.push_back(v.get<T>());
  return out;
}

void set_from_json(ParameterList& list, const std::string& key, const nlohmann::json& value, const std::string& path) {
  using Type = nlohmann::json::value_t;
  switch (value.type()) {
    case Type::object:
      for (const auto& [k, v] : value.items()) set_from_json(list.sublist(key), k, v, path + "." + k);
      if (value.empty()) list.sublist(key);
      return;
    case Type::string:
      list.set(key, value.get<std::string>());
      return;
    case Type::boolean:
      list.set(key, value.get<bool>());
      return;
    case Type::number_float:
      list.set(key, value.get<double>());
      return;
    case Type::number_integer:
    case Type::number_unsigned: {
      // Trilinos reads counts as int; a larger integer can only be meant as a number.
      const auto i = value.get<long long>();
      if (value.type() == Type::number_integer && i >= std::numeric_limits<int>::min() &&
          i <= std::numeric_limits<int>::max())
        list.set(key, static_cast<int>(i));
      else if (value.type() == Type::number_unsigned &&
               value.get<unsigned long long>() <= static_cast<unsigned long long>(std::numeric_limits<int>::max()))
        list.set(key, static_cast<int>(value.get<unsigned long long>()));
      else list.set(key, value.get<double>());
      return;
    }
    case Type::array: {
      auto all = [&](auto pred) { return std::all_of(value.begin(), value.end(), pred); };
      if (value.empty()) fail("'" + path + "': an empty array has no element type");
      if (all([](const auto& v) { return v.is_number_integer(); })) list.set(key, array_of<int>(value));
      else if (all([](const auto& v) { return v.is_number(); })) list.set(key, array_of<double>(value));
      else if (all([](const auto& v) { return v.is_string(); })) list.set(key, array_of<std::string>(value));
      else fail("'" + path + "': arrays must hold only numbers or only strings");
      return;
    }
    default:
      fail("'" + path + "': null and binary values have no parameter-list equivalent");
  }
}

}  // namespace

Teuchos::ParameterList solver_parameters_from_json(const nlohmann::json& section) {
  if (!section.is_object()) fail("the solver section must be a map of keys to values");
  ParameterList list("solver");
  for (const auto& [key, value] : section.items()) {
    // "fill_level" is "fill level": a key with spaces cannot be written in a --set path.
    const std::vector<std::string>& known = linear_solver::known_keys();
    std::string name = key;
    std::replace(name.begin(), name.end(), '_', ' ');
    if (name == key || std::find(known.begin(), known.end(), name) == known.end()) name = key;
    if (list.isParameter(name) || list.isSublist(name)) fail("'" + key + "' is given twice (as '" + name + "' too)");
    set_from_json(list, name, value, key);
  }
  return list;
}

}  // namespace fsilab
