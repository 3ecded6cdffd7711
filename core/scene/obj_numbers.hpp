// The numbers of an OBJ's vertex statements, checked before tinyobjloader reads them: it turns a
// number it cannot parse ("nan", "inf", "1,5") into 0 without a word, so a broken vertex would
// silently move to the origin.
#pragma once
#include <string>

#include <synvis/status.hpp>

namespace synvis {

// Every `v`, `vn` and `vt` statement has enough numbers (3, 3 and 1) and each is a finite decimal;
// else bad input naming the file, the line, the statement and the token.
Status checkObjNumbers(const std::string& obj_text, const std::string& path);

}  // namespace synvis
