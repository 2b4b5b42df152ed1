#include <cstdio>

int main() {
  std::puts("peacock-bench: not yet wired");
  return 0;
}
