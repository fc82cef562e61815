#include <cstdio>
int main() { std::puts("keelson " KEELSON_VERSION); return 0; }
