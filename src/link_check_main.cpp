// The program of each module's link check (parallax_module() in src/CMakeLists.txt): the module's
// objects are linked in whole around this empty main, so building it is the check.
int main() {
    return 0;
}
