// The third-party parsers the loaders call, built from their headers inside the fuzz targets (the
// library links Debian's prebuilt ones): libFuzzer only steers through code it has instrumented.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>
