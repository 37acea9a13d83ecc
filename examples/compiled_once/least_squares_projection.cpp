// The projected gradient's null-space projection, compiled once (compiled_once.hpp).
#include "../compiled_once.hpp"

template post::DynamicMatrix<> post::null_space_projector(const post::DynamicMatrix<>&);
