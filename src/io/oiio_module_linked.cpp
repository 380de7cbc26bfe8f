// A static build's OpenImageIO writer: linked in (oiio_file_writer.h).
#include "io/oiio_file_writer.h"

namespace phongrast {

const OiioFileWriter& oiioFileWriter(const std::string&) { return *phongrast_oiio_file_writer_v1(); }

} // namespace phongrast
