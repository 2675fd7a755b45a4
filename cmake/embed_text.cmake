# Build-time step: one text file (a data asset) becomes a C++ string constant, so the library
# needs no files at run time. Run as:
#   cmake -DIN=<file> -DOUT=<file.cpp> -DSYMBOL=<name> -P embed_text.cmake
# The constant is `extern const char* const inbetween::<name>;` (declare it where it is used).
if(NOT IN OR NOT OUT OR NOT SYMBOL)
  message(FATAL_ERROR "embed_text.cmake needs -DIN=<file> -DOUT=<file.cpp> -DSYMBOL=<name>")
endif()
file(READ ${IN} text)
string(FIND "${text}" ")TEXT\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )TEXT\"")
endif()
get_filename_component(name ${IN} NAME)
string(CONCAT content "// Generated at build time by cmake/embed_text.cmake from ${name}. Do not edit.\n"
            "namespace inbetween {\n"
            "extern const char* const ${SYMBOL};\n"
            "const char* const ${SYMBOL} = R\"TEXT(${text})TEXT\";\n"
            "}  // namespace inbetween\n")
file(WRITE ${OUT}.tmp "${content}")
file(RENAME ${OUT}.tmp ${OUT})
