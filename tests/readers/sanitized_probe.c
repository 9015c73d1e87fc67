/* A shared object built with -fsanitize=address,undefined: what a sanitized build's FMU is. */
int sanitized_probe(int* p) {
  return p[0] + p[1];
}
