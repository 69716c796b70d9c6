// The case-file keys of the fluid solver (fluid/): its section of the schema.
#include "core/case_schema.hpp"

namespace fsilab {

void add_fluid_keys(Schema& /*schema*/) {}

}  // namespace fsilab
