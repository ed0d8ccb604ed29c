// Placeholder: the benchmark (helper "splatter") replaces this file.
int main() { return 1; }
