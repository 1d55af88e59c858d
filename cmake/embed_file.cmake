# Writes a C++ source defining `const char* NAME` with the contents of INPUT (the bundled lifts file,
# the published values, the report templates), so they are available to the library wherever the
# executable is run from. Invoked with -DINPUT -DOUTPUT -DNAME.
file(READ "${INPUT}" content)
set(delim "liftdyn_embedded")
file(WRITE "${OUTPUT}.tmp" "// Generated from ${INPUT} by cmake/embed_file.cmake; do not edit.\n"
  "namespace liftdyn::detail {\nextern const char* const ${NAME};\n"
  "const char* const ${NAME} = R\"${delim}(${content})${delim}\";\n}  // namespace liftdyn::detail\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
