// The case-file keys of the solid solver (solid/): its section of the schema.
#include "core/case_schema.hpp"

namespace fsilab {

void add_solid_keys(Schema& /*schema*/) {}

}  // namespace fsilab
