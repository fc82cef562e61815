// keelson-batch: the headless front end (placeholder until the batch CLI lands).
#include <cstdio>
int main() { std::puts("keelson-batch " KEELSON_VERSION); return 0; }
