# tests/structure: includes run one way, in the order of docs/ARCHITECTURE.md
# (scripts/check_layers.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(check_layers ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py)
add_test(NAME structure/layers COMMAND ${check_layers} --root ${PROJECT_SOURCE_DIR})
# The check itself, on a tree with one backward include (sfi → track): it must
# fail (exit status 1) and name the line.
add_test(NAME structure/layers_catch_a_backward_include
         COMMAND sh -c "out=$(\"$@\" 2>&1); status=$?; echo \"$out\"; test $status -eq 1 && \
echo \"$out\" | grep -qF 'src/sfi/grey.h:3: module sfi includes \"track/tracker.h\" of module track'"
                 sh ${check_layers} --root ${CMAKE_CURRENT_SOURCE_DIR}/backward_tree
                 --doc ${PROJECT_SOURCE_DIR}/docs/ARCHITECTURE.md)
