# Writes OUTPUT: a C++ source defining `const char* const landergait::SYMBOL`
# with the text of INPUT, as a raw string literal.
file(READ ${INPUT} content)
file(WRITE ${OUTPUT} "// Generated from ${INPUT}; do not edit.\nnamespace landergait {\nextern const char* const ${SYMBOL};\nconst char* const ${SYMBOL} = R\"LGEMBED(${content})LGEMBED\";\n}\n")
