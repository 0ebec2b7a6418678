#include <iostream>

int main() {
  std::cout << "cellfly\n";
  return 0;
}
