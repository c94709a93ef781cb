# cmake -DIN=model.json -DOUT=file.cpp -P embed_model.cmake: the model's bytes as a C++ array
# (runtime/model/model_loader.cpp reads them as the default model).
file(READ "${IN}" hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR size "${hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
string(REGEX REPLACE "(0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,0x..,)" "\\1\n" bytes "${bytes}")
file(WRITE "${OUT}.tmp" "// Generated from ${IN} by runtime/model/embed_model.cmake; do not edit.\n"
  "namespace holostep::runtime::detail {\n"
  "extern const unsigned char kDefaultModelJson[];\n"
  "extern const unsigned long kDefaultModelJsonSize;\n"
  "const unsigned char kDefaultModelJson[] = {\n${bytes}0x00};\n"
  "const unsigned long kDefaultModelJsonSize = ${size};\n"
  "}  // namespace holostep::runtime::detail\n")
file(RENAME "${OUT}.tmp" "${OUT}")
