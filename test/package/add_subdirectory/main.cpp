// The program of the CTest package_add_subdirectory: compiled against the package as a
// subproject, prints the build configuration; exit code 0 when PNG is reported as expected.
#include <CGAL/Shear_seamless_parameterization/Build_configuration.h>

#include <cstdlib>
#include <iostream>

int main()
{
  const auto c = CGAL::Shear_seamless_parameterization::build_configuration();
  std::cout << c.to_string() << "\n";
#ifdef SSP_EXPECT_PNG
  return c.png ? EXIT_SUCCESS : EXIT_FAILURE;
#else
  return c.png ? EXIT_FAILURE : EXIT_SUCCESS;
#endif
}
