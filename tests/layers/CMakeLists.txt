# The layers hold (docs/architecture.md): a file of a module that includes
# the header of a module that is not below it does not compile. Each probe
# is one generated source, `#include "HEADER"`, compiled as a file of
# MODULE (built by its test, not by `all`); the test passes when the
# compiler cannot find the header. A control probe per module includes a
# header it may include, and must compile, so that the probes prove the
# layers and not a broken build.
set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probes)
function(fcregions_layer_probe name module header expect)
  file(WRITE ${probe_dir}/${name}.cpp "#include \"${header}\"\n")
  add_library(layer_probe_${name} OBJECT EXCLUDE_FROM_ALL ${probe_dir}/${name}.cpp)
  target_link_libraries(layer_probe_${name} PRIVATE fcregions_${module})
  add_test(NAME layers_${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layer_probe_${name})
  if(expect STREQUAL "refused")
    string(REPLACE "." "\\." pattern "${header}")
    # GCC's words, then clang's.
    set_tests_properties(layers_${name} PROPERTIES
                         PASS_REGULAR_EXPRESSION "${pattern}: No such file;'${pattern}' file not found")
  endif()
  # One probe at a time: they share the build tree.
  set_tests_properties(layers_${name} PROPERTIES RESOURCE_LOCK build_tree)
endfunction()

# Rules of docs/architecture.md, one refused include each.
fcregions_layer_probe(a_method_cannot_include_the_pipeline heuristic fcregions/solve.hpp refused)
fcregions_layer_probe(a_method_cannot_include_another_method heuristic methods/optimize.hpp refused)
fcregions_layer_probe(global_cannot_include_a_method global methods/optimize.hpp refused)
fcregions_layer_probe(the_model_cannot_include_quality model quality/quality.hpp refused)
fcregions_layer_probe(the_model_cannot_include_the_hand_limits model pipeline/hand_limits.hpp refused)
fcregions_layer_probe(the_model_cannot_include_the_constraints model constraints/constraints.hpp refused)
fcregions_layer_probe(geometry_cannot_include_the_model geometry fcregions/problem.hpp refused)
fcregions_layer_probe(closure_cannot_include_subspaces closure subspaces/subspaces.hpp refused)
fcregions_layer_probe(the_library_cannot_include_the_stores library library/library_store.hpp refused)
fcregions_layer_probe(the_pipeline_cannot_include_the_library pipeline fcregions/library.hpp refused)
fcregions_layer_probe(no_module_includes_the_umbrella figures fcregions/fcregions.hpp refused)
fcregions_layer_probe(the_library_stores_cannot_include_the_cli library_stores cli/commands.hpp refused)
fcregions_layer_probe(the_library_stores_cannot_include_the_report library_stores report/library_report.hpp refused)
fcregions_layer_probe(the_figures_cannot_include_the_report figures report/svg_writer.hpp refused)
# Controls: includes the layers allow.
fcregions_layer_probe(the_report_may_include_the_stores report library/library_query.hpp allowed)
fcregions_layer_probe(a_method_may_include_the_model heuristic model/affine.hpp allowed)
fcregions_layer_probe(global_may_include_the_subspaces global subspaces/grow.hpp allowed)
fcregions_layer_probe(the_pipeline_may_include_every_method pipeline methods/optimize.hpp allowed)

# No bare include in a module (the compiler would find "x.hpp" beside the
# including file, whatever the layers): every project include names its
# module's folder or fcregions/.
add_test(NAME layers_every_include_names_its_module
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
