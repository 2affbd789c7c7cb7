# The documentation site (mkdocs.yml, docs/): no GoogleTest.
#   docs_build            the command reference generated from the built program's --help
#                         (scripts/gen-cli-docs), then `mkdocs build --strict` of a copy of the
#                         site's sources into a temporary folder: a broken link, a missing page or
#                         any other mkdocs warning fails; also every relative link of README.md.
#   docs_getting_started  every shell block marked `<!-- runnable -->` in docs/getting-started.md
#                         run with the built program, each in a fresh temporary folder
#                         (scripts/run-doc-blocks); the first failing block fails the test.
# mkdocs and mkdocs-material come from scripts/setup --test (the packages ./braver test installs).
add_test(NAME docs_build
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_build.sh $<TARGET_FILE:braver> ${CMAKE_SOURCE_DIR})
add_test(NAME docs_getting_started
         COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/run-doc-blocks $<TARGET_FILE:braver>
                 ${CMAKE_SOURCE_DIR}/docs/getting-started.md)
set_tests_properties(docs_build docs_getting_started PROPERTIES TIMEOUT 300)
