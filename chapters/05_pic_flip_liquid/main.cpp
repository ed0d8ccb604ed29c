// Placeholder: the program (helper "core") replaces this file.
int main() { return 1; }
