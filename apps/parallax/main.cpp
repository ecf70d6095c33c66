#include <cstdio>
int main() { std::puts("parallax " PARALLAX_VERSION); }
