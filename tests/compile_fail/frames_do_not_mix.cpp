// Frames are types: a body-axis vector does not add to an ECI one without a rotation.
// expect: no match for .*operator\+|invalid operands

#include <post/core/vector.hpp>

int main() {
  const post::Vector3<post::Eci> r(1.0, 2.0, 3.0);
#ifdef POST_SHOULD_COMPILE
  const post::Vector3<post::Eci> sum = r + post::Vector3<post::Eci>(1.0, 0.0, 0.0);
#else
  const post::Vector3<post::Eci> sum = r + post::Vector3<post::Body>(1.0, 0.0, 0.0);
#endif
  return sum.x() > 0.0 ? 0 : 1;
}
