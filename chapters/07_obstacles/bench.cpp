// Chapter 07's benchmark (the bench part writes it).
int main() { return 1; }
