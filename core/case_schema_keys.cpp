// The keys of a case file's own sections (what is solved, the geometry, the time window, the
// verification problems' data, the linear solver, the output); each physics module adds its
// section from core/case_schema_<module>.cpp. Adding a section is a few lines here: declare the
// section, then its keys (parents before children); nothing else needs to change.
#include "core/case_schema.hpp"

#include <filesystem>

namespace fsilab {

namespace {

using nlohmann::json;

void add_problem_keys(Schema& s) {
  s.string("name")
      .default_from([](const json&, const std::filesystem::path& file) { return json(file.stem().string()); })
      .describe(
          "short name of the case; names the default output directory "
          "(default: the case file's name without .yaml)");
  s.string("description").default_to("").describe("one paragraph: what the case computes and checks");
  s.string("problem")
      .require()
      .one_of({"poisson", "linear-elasticity", "fluid", "solid", "fsi", "added-mass-model"})
      .describe("which equations are solved");
  s.string("strategy")
      .default_to("unified")
      .one_of({"unified", "explicit", "constant", "aitken", "iqn-ils", "anderson"})
      .describe(
          "FSI solution strategy: monolithic 'unified' or a partitioned coupling scheme "
          "(unused by the verification problems)");
}

void add_geometry_keys(Schema& s) {
  s.section("geometry")
      .require_when("problem", {"poisson", "linear-elasticity", "fluid", "solid", "fsi"})
      .optional()
      .describe("the domain and its mesh (the added-mass model has none)");
  s.string("geometry.generator").one_of({"unit-box"}).describe("built-in parametric geometry (unit-box: [0,1]^dim)");
  s.path("geometry.file")
      .with_extensions({".msh", ".geo"})
      .describe("gmsh mesh (.msh) or geometry (.geo), relative to the case file");
  s.exactly_one_of("geometry", {"generator", "file"});
  s.integer("geometry.dim").require().one_of({2, 3}).describe("space dimension");
  s.number("geometry.h")
      .greater_than(0)
      .require_when("geometry.generator")
      .in_unit("m")
      .describe("cell size on level 0");
  s.integer("geometry.level")
      .at_least(0)
      .default_to(0)
      .describe("mesh level: each level refines level 0 uniformly once");
  s.free_section("geometry.parameters")
      .only_when("geometry.file")
      .describe("numbers passed to the .geo file's DefineConstant[ name = {..., Name \"Parameters/name\"} ]");
  s.string_list("geometry.regions")
      .describe("keep only the cells of these physical groups (e.g. [fluid]); default: all cells");
}

void add_time_keys(Schema& s) {
  s.section("time").optional().describe("time window (absent for steady problems)");
  s.number("time.dt").require().greater_than(0).in_unit("s").describe("time step");
  s.number("time.end").require().at_least(0).in_unit("s").describe("end time");
  s.integer("time.steps").at_least(1).describe("stop after this many steps even if 'end' is not reached (optional)");
  s.boolean("time.steady")
      .only_when("problem", {"fsi"})
      .default_to(false)
      .describe(
          "solve the steady state at time.end directly (Newton on the unified continuum's steady system, or the "
          "steady fluid and the static solid coupled by the scheme) instead of marching to it; one 'step'");
}

/// The verification problems' exact solution and discretisation, and the linear solver.
void add_discretisation_keys(Schema& s) {
  s.section("manufactured")
      .only_when("problem", {"poisson", "linear-elasticity"})
      .describe("manufactured exact solution of the verification problems");
  s.string("manufactured.solution")
      .default_to("sine")
      .one_of({"sine"})
      .describe("exact solution from which the source term and boundary data are derived");
  s.number("manufactured.E")
      .only_when("problem", {"linear-elasticity"})
      .greater_than(0)
      .default_to(1.0)
      .in_unit("Pa")
      .describe("Young's modulus");
  s.number("manufactured.nu")
      .only_when("problem", {"linear-elasticity"})
      .at_least(0)
      .below(0.5)
      .default_to(0.3)
      .describe("Poisson's ratio");

  s.section("fem").describe("finite element discretisation");
  s.integer("fem.degree").default_to(1).one_of({1, 2}).describe("Lagrange polynomial degree");

  s.free_section("solver").describe(
      "linear solver; keys other than 'type' are passed on to the Teuchos parameter list");
  s.string("solver.type")
      .default_to("auto")
      .one_of({"auto", "direct", "krylov"})
      .describe(
          "auto (direct, except 3D systems above 'direct limit' rows: GMRES with Teko SIMPLEC-AMG or MueLu; "
          "the direct package UMFPACK in 2D, MUMPS in 3D), direct (the 'direct package': "
          "UMFPACK, MUMPS or an Amesos2 solver) or krylov (Belos with a preconditioner)");
}

void add_output_keys(Schema& s) {
  s.section("output").describe("what the run writes");
  s.string("output.directory")
      .default_from([](const json& settings, const std::filesystem::path&) {
        return json("out/" + settings.at("name").get<std::string>());
      })
      .describe("output directory, relative to the working directory (default: out/<name>)");
  s.boolean("output.fields").default_to(true).describe("write fields.xdmf + fields.h5");
  s.integer("output.interval").at_least(1).default_to(1).describe("write fields every this many steps");
  s.number("output.checkpoint_minutes")
      .default_to(10.0)
      .at_least(0)
      .in_unit("min")
      .describe(
          "write <output>/checkpoint.h5 whenever this much wall-clock time has passed since the last one, "
          "beside the step interval (unified/coupling.checkpoint_interval), at the end and on SIGINT/SIGTERM, "
          "so that a killed run loses at most this much (0: no wall-clock checkpoints)");
}

Schema build_case_schema() {
  Schema s;
  add_problem_keys(s);
  add_geometry_keys(s);
  add_time_keys(s);
  add_discretisation_keys(s);
  // Each physics module's keys live in a file of their own (case_schema_<module>.cpp).
  add_fluid_keys(s);
  add_solid_keys(s);
  add_coupling_keys(s);
  add_unified_keys(s);
  add_model_keys(s);
  add_valve_keys(s);
  add_hinge_keys(s);
  add_output_keys(s);
  return s;
}

}  // namespace

const Schema& case_schema() {
  static const Schema schema = build_case_schema();
  return schema;
}

}  // namespace fsilab
