// tinygltf's implementation, compiled here with our flags (and sanitizers, in the ASan and fuzz
// builds) from Debian's header, rather than linked from libtinygltf.so: the reader parses files
// users bring, so it is checked like our own code. Images are never decoded (GltfImport sets a
// loader that skips them) and the writer embeds nothing, so stb is not needed.
// TINYGLTF_NO_STB_IMAGE, _NO_STB_IMAGE_WRITE and _NO_EXTERNAL_IMAGE are set for every file of the
// module (engine/CMakeLists.txt): the header's classes differ with them, so all users must agree.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
