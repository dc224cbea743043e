// One seed step, scalar and batched, through the installed headers only.
#include <cstdio>
#include <span>

#include <strapbench/kernels/catalogue.hpp>

int main() {
  using namespace strapbench;
  auto s = NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 0.5, 0.0, 0.0);
  const Increment<double> in{{0.0, 0.0, 0.0}, {0.0, 0.0, -0.098}, 0.01};
  SeedKernel::step<double>(s, std::span<const Increment<double>, 1>(&in, 1));
  auto b = NavState<Batch>::initial(Quat<Batch>::identity(), Vec3<Batch>::zero(), Batch(0.5), Batch(0.0),
                                    Batch(0.0));
  const Increment<Batch> inb{
      {Batch(0.0), Batch(0.0), Batch(0.0)}, {Batch(0.0), Batch(0.0), Batch(-0.098)}, Batch(0.01)};
  SeedKernel::step<Batch>(b, std::span<const Increment<Batch>, 1>(&inb, 1));
  std::printf("%d kernels; seed v_D scalar %.6g, lane 0 %.6g\n", Catalogue::size, s.v_n.z,
              lane_get(b.v_n.z, 0));
  return s.v_n.z == lane_get(b.v_n.z, 0) ? 0 : 1;
}
