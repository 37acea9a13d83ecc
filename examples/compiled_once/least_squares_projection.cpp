// The projected gradient's null-space projection, compiled once (compiled_once.hpp).
#include "../compiled_once.hpp"

template post::NullSpaceProjection<> post::null_space_projection(const post::DynamicMatrix<>&,
                                                                 const post::DynamicVector<>&);
