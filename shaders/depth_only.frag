// The sun shadow pass writes depth only.
void main() {}
