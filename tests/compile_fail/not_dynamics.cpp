// The phase engine flies only a Dynamics: equations without a piece function are refused.
// expect: constraints not satisfied|template constraint failure

#include <post/dynamics/translational3.hpp>
#include <post/planet/no_atmosphere.hpp>
#include <post/trajectory/phase_engine.hpp>

#ifdef POST_SHOULD_COMPILE
using Equations = post::Translational3<post::NoAtmosphere<>>;
#else
/// The 3DOF equations with their piece function hidden.
struct Equations : post::Translational3<post::NoAtmosphere<>> {
  using Translational3::Translational3;
  void piece() const = delete;
};
#endif

int main() {
  return sizeof(post::PhaseEngine<Equations>) > 0 ? 0 : 1;
}
