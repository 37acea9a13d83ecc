// The searches' minimum-norm solution, compiled once (compiled_once.hpp).
#include "../compiled_once.hpp"

template post::DynamicVector<> post::minimum_norm_solution(const post::DynamicMatrix<>&, const post::DynamicVector<>&,
                                                           const double&);
