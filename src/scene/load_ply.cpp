// PLY (Stanford polygon format): ASCII, binary_little_endian and
// binary_big_endian. Reads element "vertex" (x, y, z and optionally nx, ny,
// nz, of any scalar type, and red, green, blue: integers normalised, floats
// as they are) and element "face" (list property "vertex_indices" or
// "vertex_index", any count and index types); every other property and
// element is read past. Polygons are triangulated in their plane, correctly
// when concave (polygon_triangulation.h; a face that comes before its
// vertices, which no writer we know does, is a fan and a warning). A normal of
// zero length or not finite is repaired (normal_repair.h) with a warning
// naming the vertex ("vertex 12": ASCII lines and binary offsets are not at
// hand where values are stored).
//
// Errors: "file:LINE: ..." in the header and in ASCII data, "file: byte N:
// ..." in binary data (N = offset of the element or value that is wrong).
// ASCII data is read one element per line, as every writer we know does; this
// lets a short or long line be reported where it is.
#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "scene/load_context.h"
#include "scene/normal_repair.h"
#include "scene/polygon_triangulation.h"
#include "scene/quick_look.h"
#include "scene/text_reader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>
#include <vector>

namespace phongrast {
namespace {

enum class Format { Ascii, BinaryLittle, BinaryBig };

enum class Type : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Type> parseType(std::string_view s)
{
    if (s == "char" || s == "int8") return Type::Int8;
    if (s == "uchar" || s == "uint8") return Type::UInt8;
    if (s == "short" || s == "int16") return Type::Int16;
    if (s == "ushort" || s == "uint16") return Type::UInt16;
    if (s == "int" || s == "int32") return Type::Int32;
    if (s == "uint" || s == "uint32") return Type::UInt32;
    if (s == "float" || s == "float32") return Type::Float32;
    if (s == "double" || s == "float64") return Type::Float64;
    return std::nullopt;
}

std::size_t sizeOf(Type t)
{
    switch (t) {
    case Type::Int8: case Type::UInt8: return 1;
    case Type::Int16: case Type::UInt16: return 2;
    case Type::Int32: case Type::UInt32: case Type::Float32: return 4;
    case Type::Float64: return 8;
    }
    return 0;
}

bool isInteger(Type t) { return t != Type::Float32 && t != Type::Float64; }

struct Property {
    std::string name;
    Type type = Type::Float32; // of the values
    bool isList = false;
    Type countType = Type::UInt8;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
    std::size_t headerLine = 0;
};

// Where the properties the mesh needs sit in their element.
struct VertexLayout {
    int xyz[3] = {-1, -1, -1};
    int normal[3] = {-1, -1, -1};
    bool hasNormals() const { return normal[0] >= 0; }
    // red green blue: integers divided by their type's largest value (uchar
    // by 255), float or double as they are; the vertex's kd = ka (Mesh::colors).
    // Only all three make a colour; one or two alone are skipped like any
    // other property.
    int color[3] = {-1, -1, -1};
    double colorDivisor[3] = {1.0, 1.0, 1.0};
    bool hasColors() const { return color[0] >= 0; }
};

class PlyParser {
public:
    PlyParser(std::string_view bytes, const std::string& path, LoadBudget& budget, LoadWarnings& warnings)
        : path_(path), bytes_(bytes), budget_(budget), warnings_(warnings)
    {
    }

    // Reading by range (a distributed rank's share): every element is read,
    // checked and triangulated as parse() does, but only triangles first ..
    // first + count - 1 of the faces' triangles are kept (with the file's
    // vertex numbers). Normals repaired from the faces around a vertex
    // cannot be had from a range: then parse() throws, after the whole file
    // was read, and needsEveryFace() says why.
    struct Range {
        std::uint64_t first = 0, count = 0;
    };
    void setRange(const Range& range) { range_ = range; }
    // After parse(): the triangles of the whole file.
    std::uint64_t trianglesInFile() const { return trianglesSeen_; }
    // After parse() (or its Error) with a range: a normal needed repairing.
    bool needsEveryFace() const { return repairNormals_; }
    // Reads the header only and tells whether the vertices have nx ny nz.
    bool headerHasNormals()
    {
        readHeader();
        return layout_.hasNormals();
    }

    Mesh parse()
    {
        readHeader();
        mesh_.name = fileNameOf(path_);
        mesh_.material = quickLookMaterial();
        if (format_ == Format::Ascii) readAscii();
        else readBinary();
        if (trianglesSeen_ == 0) throw Error(path_ + ": no faces (point clouds are not drawn)");
        if (range_) {
            if (repairNormals_)
                throw Error(path_ + ": zero or non-finite normals are repaired from every face around them, which a "
                                    "range of the faces cannot give (load the file whole)");
            if (range_->first > trianglesSeen_ || range_->count > trianglesSeen_ - range_->first)
                throw Error(path_ + ": triangles " + std::to_string(range_->first) + " .. " +
                            std::to_string(range_->first + range_->count) + " (exclusive) asked for, but the faces make " +
                            std::to_string(trianglesSeen_));
        }
        if (repairNormals_) {
            repairMarkedNormals(mesh_, path_);
            budget_.require(path_ + " (vertices of repaired normals)", countOf(mesh_));
        }
        return std::move(mesh_);
    }

private:
    // ---- header -----------------------------------------------------------

    void readHeader()
    {
        LineCursor lines(bytes_);
        std::string_view line;
        if (!lines.next(line) || trimSpace(line) != "ply") throwLineError(path_, 1, "not a PLY file (no 'ply' magic)");
        bool haveFormat = false;
        for (;;) {
            if (!lines.next(line)) throwLineError(path_, lines.lineNumber(), "header has no end_header");
            const std::size_t ln = lines.lineNumber();
            TokenCursor tokens(line);
            std::string_view keyword;
            if (!tokens.next(keyword)) continue;
            if (keyword == "comment" || keyword == "obj_info") continue;
            if (keyword == "end_header") {
                dataOffset_ = lines.offset();
                dataLine_ = ln;
                break;
            }
            if (keyword == "format") {
                std::string_view f, version;
                if (!tokens.next(f) || !tokens.next(version) || !tokens.empty())
                    throwLineError(path_, ln, "format line must be 'format TYPE 1.0'");
                if (f == "ascii") format_ = Format::Ascii;
                else if (f == "binary_little_endian") format_ = Format::BinaryLittle;
                else if (f == "binary_big_endian") format_ = Format::BinaryBig;
                else throwLineError(path_, ln, "unknown format '" + printable(f) + "'");
                if (version != "1.0") throwLineError(path_, ln, "unsupported version '" + printable(version) + "'");
                haveFormat = true;
            } else if (keyword == "element") {
                readElementLine(tokens, ln);
            } else if (keyword == "property") {
                readPropertyLine(tokens, ln);
            } else if (elements_.empty()) {
                // Blender 2.4x wrote its "Created by ..." line without the
                // comment keyword (Wuson.ply); before the first element such a
                // line is read as a comment. Later, it is more likely a typo.
                continue;
            } else {
                throwLineError(path_, ln, "unknown header keyword '" + printable(keyword) + "'");
            }
        }
        if (!haveFormat) throwLineError(path_, dataLine_, "header has no format line");
        checkLayout();
    }

    void readElementLine(TokenCursor& tokens, std::size_t ln)
    {
        std::string_view name, countToken;
        long long count;
        if (!tokens.next(name) || !tokens.next(countToken) || !tokens.empty())
            throwLineError(path_, ln, "element line must be 'element NAME COUNT'");
        if (!parseInteger(countToken, count) || count < 0)
            throwLineError(path_, ln, "bad element count '" + printable(countToken) + "'");
        for (const Element& e : elements_)
            if (e.name == name) throwLineError(path_, ln, "element '" + printable(name) + "' is declared twice");
        Element e;
        e.name = std::string(name);
        e.count = std::uint64_t(count);
        e.headerLine = ln;
        if (e.name == "vertex" && e.count > kMaxLoadedVertices)
            throwLineError(path_, ln, std::to_string(e.count) + " vertices is more than the limit of " +
                                          std::to_string(kMaxLoadedVertices));
        if (e.name == "face" && e.count > kMaxLoadedTriangles)
            throwLineError(path_, ln, std::to_string(e.count) + " faces is more than the limit of " +
                                          std::to_string(kMaxLoadedTriangles));
        elements_.push_back(std::move(e));
    }

    void readPropertyLine(TokenCursor& tokens, std::size_t ln)
    {
        if (elements_.empty()) throwLineError(path_, ln, "property before any element");
        Property p;
        std::string_view first, t, name;
        if (!tokens.next(first)) throwLineError(path_, ln, "property line needs a type and a name");
        if (first == "list") {
            std::string_view ct;
            if (!tokens.next(ct) || !tokens.next(t) || !tokens.next(name) || !tokens.empty())
                throwLineError(path_, ln, "list property must be 'property list COUNTTYPE TYPE NAME'");
            const auto countType = parseType(ct);
            if (!countType) throwLineError(path_, ln, "unknown type '" + printable(ct) + "'");
            if (!isInteger(*countType)) throwLineError(path_, ln, "list count type must be an integer type");
            p.isList = true;
            p.countType = *countType;
        } else {
            t = first;
            if (!tokens.next(name) || !tokens.empty()) throwLineError(path_, ln, "property line must be 'property TYPE NAME'");
        }
        const auto type = parseType(t);
        if (!type) throwLineError(path_, ln, "unknown type '" + printable(t) + "'");
        p.type = *type;
        p.name = std::string(name);
        for (const Property& q : elements_.back().properties)
            if (q.name == p.name) throwLineError(path_, ln, "property '" + p.name + "' is declared twice");
        elements_.back().properties.push_back(std::move(p));
    }

    int findProperty(const Element& e, std::string_view name) const
    {
        for (std::size_t i = 0; i < e.properties.size(); ++i)
            if (e.properties[i].name == name) return int(i);
        return -1;
    }

    // Finds the vertex colour properties red green blue (all three, scalars).
    void findColors(const Element& e)
    {
        static const char* names[3] = {"red", "green", "blue"};
        int color[3];
        for (int k = 0; k < 3; ++k) {
            color[k] = findProperty(e, names[k]);
            if (color[k] < 0 || e.properties[std::size_t(color[k])].isList) return; // no colour: skipped
        }
        for (int k = 0; k < 3; ++k) {
            layout_.color[k] = color[k];
            switch (e.properties[std::size_t(color[k])].type) {
            case Type::Int8: layout_.colorDivisor[k] = 127.0; break;
            case Type::UInt8: layout_.colorDivisor[k] = 255.0; break;
            case Type::Int16: layout_.colorDivisor[k] = 32767.0; break;
            case Type::UInt16: layout_.colorDivisor[k] = 65535.0; break;
            case Type::Int32: layout_.colorDivisor[k] = 2147483647.0; break;
            case Type::UInt32: layout_.colorDivisor[k] = 4294967295.0; break;
            case Type::Float32: case Type::Float64: layout_.colorDivisor[k] = 1.0; break;
            }
        }
    }

    // Finds x y z (nx ny nz) and the face index list, and reserves memory.
    void checkLayout()
    {
        for (std::size_t i = 0; i < elements_.size(); ++i) {
            const Element& e = elements_[i];
            if (e.name == "vertex") {
                vertexElement_ = int(i);
                static const char* names[3] = {"x", "y", "z"};
                static const char* nnames[3] = {"nx", "ny", "nz"};
                int normalsFound = 0;
                for (int k = 0; k < 3; ++k) {
                    layout_.xyz[k] = findProperty(e, names[k]);
                    if (layout_.xyz[k] < 0)
                        throwLineError(path_, e.headerLine, std::string("element vertex has no property ") + names[k]);
                    if (e.properties[std::size_t(layout_.xyz[k])].isList)
                        throwLineError(path_, e.headerLine, std::string("vertex property ") + names[k] + " is a list");
                    layout_.normal[k] = findProperty(e, nnames[k]);
                    if (layout_.normal[k] >= 0) {
                        ++normalsFound;
                        if (e.properties[std::size_t(layout_.normal[k])].isList)
                            throwLineError(path_, e.headerLine, std::string("vertex property ") + nnames[k] + " is a list");
                    }
                }
                if (normalsFound != 0 && normalsFound != 3)
                    throwLineError(path_, e.headerLine, "element vertex has some of nx, ny, nz but not all three");
                findColors(e);
            } else if (e.name == "face") {
                faceElement_ = int(i);
                faceList_ = findProperty(e, "vertex_indices");
                if (faceList_ < 0) faceList_ = findProperty(e, "vertex_index");
                if (faceList_ < 0)
                    throwLineError(path_, e.headerLine, "element face has no list property vertex_indices or vertex_index");
                const Property& p = e.properties[std::size_t(faceList_)];
                if (!p.isList) throwLineError(path_, e.headerLine, "face property " + p.name + " is not a list");
                if (!isInteger(p.type)) throwLineError(path_, e.headerLine, "face vertex indices must have an integer type");
            }
            if (e.count > 0 && e.properties.empty())
                throwLineError(path_, e.headerLine, "element '" + e.name + "' has a count but no properties");
        }
        if (vertexElement_ < 0) throwLineError(path_, dataLine_, "header declares no element vertex");
        if (faceElement_ < 0) throw Error(path_ + ": no faces (point clouds are not drawn)");

        // Counts from the header are only trusted as far as the file can hold
        // them: an element takes at least its fixed-size values (binary) or
        // one character and a separator per value (ASCII), and a face list at
        // least 3 indices. Memory is reserved for no more elements than that;
        // a count beyond it then fails where the data runs out, with its line
        // or byte offset.
        const std::uint64_t available = bytes_.size() - dataOffset_;
        const auto plausible = [&](int index) {
            const Element& e = elements_[std::size_t(index)];
            std::uint64_t perElement = 0;
            for (std::size_t k = 0; k < e.properties.size(); ++k) {
                const Property& p = e.properties[k];
                const bool faceList = index == faceElement_ && int(k) == faceList_;
                if (format_ == Format::Ascii) perElement += faceList ? 8 : 2;
                else perElement += p.isList ? sizeOf(p.countType) + (faceList ? 3 * sizeOf(p.type) : 0) : sizeOf(p.type);
            }
            return std::size_t(std::min<std::uint64_t>(e.count, (available + 1) / std::max<std::uint64_t>(perElement, 1)));
        };
        // The scene's budget is asked before reserving: with the counts the
        // file's size allows (an honest file's own), and again for the
        // triangles a polygon adds beyond one per face (addFace).
        std::size_t vertices = plausible(vertexElement_), faces = plausible(faceElement_);
        if (range_) {
            faces = std::size_t(std::min<std::uint64_t>(faces, range_->count));

        }
        reserved_ = {vertices, layout_.hasNormals() ? vertices : 0, faces};
        budget_.require(path_ + ":" + std::to_string(elements_[std::size_t(vertexElement_)].headerLine) +
                            " (the counts of the header)",
                        reserved_);
        mesh_.positions.reserve(vertices);
        if (layout_.hasNormals()) mesh_.normals.reserve(vertices);
        if (layout_.hasColors()) mesh_.colors.reserve(vertices);
        mesh_.triangles.reserve(faces);
    }

    // ---- values shared by both encodings -----------------------------------

    std::uint64_t vertexCount() const { return elements_[std::size_t(vertexElement_)].count; }

    // Stores one vertex; returns an error text or nullptr.
    const char* addVertex(const double* values)
    {
        const auto value = [&](auto property) { return toFloatOrNaN(values[property]); };
        const glm::vec3 p(value(layout_.xyz[0]), value(layout_.xyz[1]), value(layout_.xyz[2]));
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return "position is not finite";
        mesh_.positions.push_back(p);
        if (layout_.hasNormals()) {
            // From the float values (what a float file means).
            const std::optional<glm::vec3> n =
                unitInDouble({value(layout_.normal[0]), value(layout_.normal[1]), value(layout_.normal[2])});
            if (!n) {
                warnings_.add(path_, "vertex " + std::to_string(mesh_.positions.size() - 1), "zero-length or non-finite normal",
                              "replaced by the averaged normal of its corners");
                repairNormals_ = true;
            }
            mesh_.normals.push_back(n ? *n : glm::vec3(0.0f)); // the mark of normal_repair.h
        }
        if (layout_.hasColors()) {
            glm::vec3 c;
            for (int k = 0; k < 3; ++k) c[k] = toFloatOrNaN(values[layout_.color[k]] / layout_.colorDivisor[k]);
            if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) return "colour is not finite";
            if (c.x < 0.0f || c.y < 0.0f || c.z < 0.0f) return "colour is negative";
            mesh_.colors.push_back(c);
        }
        return nullptr;
    }

    // Fan-triangulates one face; returns an error text or "".
    std::string addFace(const std::vector<long long>& indices)
    {
        if (indices.size() < 3) return "face has " + std::to_string(indices.size()) + " vertices, needs at least 3";
        for (long long i : indices)
            if (i < 0 || std::uint64_t(i) >= vertexCount())
                return "vertex index " + std::to_string(i) + " is out of range (" + std::to_string(vertexCount()) +
                       " vertices)";
        if (trianglesSeen_ + indices.size() - 2 > kMaxLoadedTriangles)
            return "more than " + std::to_string(kMaxLoadedTriangles) + " triangles";
        if (GeometryCount more{reserved_.vertices, reserved_.normals, mesh_.triangles.size() + indices.size() - 2};
            more.triangles > reserved_.triangles && !budget_.fits(more)) {
            try {
                budget_.require("the file so far", more);
            } catch (const Error& e) {
                return e.what();
            }
        }
        const std::uint64_t face = faceCount_++;
        if (indices.size() == 3) {
            keepTriangle({std::uint32_t(indices[0]), std::uint32_t(indices[1]), std::uint32_t(indices[2])});
            return {};
        }
        const std::string where = "face " + std::to_string(face);
        faceTriangles_.clear();
        if (mesh_.positions.size() < vertexCount()) {
            for (std::uint32_t k = 1; k + 1 < indices.size(); ++k) faceTriangles_.push_back({0u, k, k + 1});
            warnings_.add(path_, where, "polygon before its vertices", "triangulated as a fan (not checked for concavity)");
        } else {
            facePositions_.clear();
            for (long long i : indices) facePositions_.push_back(mesh_.positions[std::size_t(i)]);
            const PolygonProblem problem = triangulatePolygon(facePositions_, faceTriangles_);
            if (problem != PolygonProblem::None)
                warnings_.add(path_, where, polygonProblemFeature(problem), polygonProblemMessage(problem));
        }
        for (const auto& t : faceTriangles_)
            keepTriangle({std::uint32_t(indices[t[0]]), std::uint32_t(indices[t[1]]), std::uint32_t(indices[t[2]])});
        return {};
    }

    // The next triangle of the file: kept unless reading a range it is not in.
    void keepTriangle(const glm::uvec3& t)
    {
        if (!range_ || (trianglesSeen_ >= range_->first && trianglesSeen_ - range_->first < range_->count))
            mesh_.triangles.push_back(t);
        ++trianglesSeen_;
    }

    std::string elementLabel(const Element& e, std::uint64_t index) const
    {
        return e.name + " " + std::to_string(index) + ": ";
    }

    // ---- ASCII --------------------------------------------------------------

    void readAscii()
    {
        LineCursor lines(std::string_view(bytes_), dataOffset_);
        std::size_t lineBase = dataLine_; // LineCursor counts from 0 again
        std::vector<double> values;
        std::vector<long long> indices;
        std::string_view line;
        const auto nextDataLine = [&](const Element& e, std::uint64_t index) {
            for (;;) {
                if (!lines.next(line))
                    throwLineError(path_, lineBase + lines.lineNumber() + 1,
                                   "unexpected end of file: " + elementLabel(e, index) + "expected " +
                                       std::to_string(e.count) + " " + e.name + " elements (declared on line " +
                                       std::to_string(e.headerLine) + ")");
                if (!trimSpace(line).empty()) return;
            }
        };
        for (std::size_t ei = 0; ei < elements_.size(); ++ei) {
            const Element& e = elements_[ei];
            values.assign(e.properties.size(), 0.0);
            for (std::uint64_t n = 0; n < e.count; ++n) {
                nextDataLine(e, n);
                const std::size_t ln = lineBase + lines.lineNumber();
                TokenCursor tokens(line);
                std::string_view token;
                const auto fail = [&](const std::string& what) { throwLineError(path_, ln, elementLabel(e, n) + what); };
                for (std::size_t k = 0; k < e.properties.size(); ++k) {
                    const Property& p = e.properties[k];
                    if (!p.isList) {
                        if (!tokens.next(token)) fail("too few values (property " + p.name + " is missing)");
                        values[k] = asciiValue(token, p.type, p.name, fail);
                        continue;
                    }
                    if (!tokens.next(token)) fail("too few values (list " + p.name + " is missing)");
                    const double count = asciiValue(token, p.countType, p.name + " count", fail);
                    if (count < 0) fail("negative list count for " + p.name);
                    const bool faceList = int(ei) == faceElement_ && int(k) == faceList_;
                    if (faceList) indices.clear();
                    for (double c = 0; c < count; ++c) {
                        if (!tokens.next(token))
                            fail("list " + p.name + " has fewer than its " + std::to_string((long long)count) + " entries");
                        const double v = asciiValue(token, p.type, p.name, fail);
                        if (faceList) indices.push_back((long long)v);
                    }
                }
                if (tokens.next(token)) fail("more values than the header declares ('" + printable(token) + "')");
                if (int(ei) == vertexElement_) {
                    if (const char* err = addVertex(values.data())) fail(err);
                } else if (int(ei) == faceElement_) {
                    if (const std::string err = addFace(indices); !err.empty()) fail(err);
                }
            }
        }
        while (lines.next(line))
            if (!trimSpace(line).empty())
                throwLineError(path_, lineBase + lines.lineNumber(), "data after the last element the header declares");
    }

    template <class Fail>
    double asciiValue(std::string_view token, Type type, const std::string& name, const Fail& fail) const
    {
        if (isInteger(type)) {
            long long v;
            if (!parseInteger(token, v)) fail("bad integer '" + printable(token) + "' for " + name);
            if (!fitsType(v, type)) fail("value " + printable(token) + " does not fit the type of " + name);
            return double(v);
        }
        double v;
        if (!parseDouble(token, v)) fail("bad number '" + printable(token) + "' for " + name);
        return v;
    }

    static bool fitsType(long long v, Type t)
    {
        switch (t) {
        case Type::Int8: return v >= -128 && v <= 127;
        case Type::UInt8: return v >= 0 && v <= 255;
        case Type::Int16: return v >= -32768 && v <= 32767;
        case Type::UInt16: return v >= 0 && v <= 65535;
        case Type::Int32: return v >= INT32_MIN && v <= INT32_MAX;
        case Type::UInt32: return v >= 0 && v <= (long long)UINT32_MAX;
        default: return true;
        }
    }

    // ---- binary -------------------------------------------------------------

    template <class T>
    T load(std::size_t at) const
    {
        T v;
        std::memcpy(&v, bytes_.data() + at, sizeof(T));
        if ((format_ == Format::BinaryBig) != (std::endian::native == std::endian::big)) {
            auto* b = reinterpret_cast<unsigned char*>(&v);
            for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
        }
        return v;
    }

    double binaryValue(std::size_t at, Type t) const
    {
        switch (t) {
        case Type::Int8: return double(load<std::int8_t>(at));
        case Type::UInt8: return double(load<std::uint8_t>(at));
        case Type::Int16: return double(load<std::int16_t>(at));
        case Type::UInt16: return double(load<std::uint16_t>(at));
        case Type::Int32: return double(load<std::int32_t>(at));
        case Type::UInt32: return double(load<std::uint32_t>(at));
        case Type::Float32: return double(load<float>(at));
        case Type::Float64: return load<double>(at);
        }
        return 0.0;
    }

    void readBinary()
    {
        std::size_t at = dataOffset_;
        const std::size_t size = bytes_.size();
        std::vector<double> values;
        std::vector<long long> indices;
        for (std::size_t ei = 0; ei < elements_.size(); ++ei) {
            const Element& e = elements_[ei];
            values.assign(e.properties.size(), 0.0);
            for (std::uint64_t n = 0; n < e.count; ++n) {
                const std::size_t elementStart = at;
                const auto fail = [&](std::size_t offset, const std::string& what) {
                    throwByteError(path_, offset, elementLabel(e, n) + what);
                };
                const auto need = [&](std::size_t bytes, const std::string& what) {
                    if (bytes > size - at)
                        fail(at, "unexpected end of file reading " + what + " (" + std::to_string(e.count) + " " +
                                     e.name + " elements declared on line " + std::to_string(e.headerLine) + ")");
                };
                for (std::size_t k = 0; k < e.properties.size(); ++k) {
                    const Property& p = e.properties[k];
                    if (!p.isList) {
                        need(sizeOf(p.type), p.name);
                        values[k] = binaryValue(at, p.type);
                        at += sizeOf(p.type);
                        continue;
                    }
                    need(sizeOf(p.countType), p.name + " count");
                    const double count = binaryValue(at, p.countType);
                    if (count < 0) fail(at, "negative list count for " + p.name);
                    at += sizeOf(p.countType);
                    const std::size_t listBytes = std::size_t(count) * sizeOf(p.type);
                    need(listBytes, "the " + std::to_string((long long)count) + " entries of " + p.name);
                    const bool faceList = int(ei) == faceElement_ && int(k) == faceList_;
                    if (faceList) {
                        indices.clear();
                        for (std::size_t c = 0; c < std::size_t(count); ++c)
                            indices.push_back((long long)binaryValue(at + c * sizeOf(p.type), p.type));
                    }
                    at += listBytes;
                }
                if (int(ei) == vertexElement_) {
                    if (const char* err = addVertex(values.data())) fail(elementStart, err);
                } else if (int(ei) == faceElement_) {
                    if (const std::string err = addFace(indices); !err.empty()) fail(elementStart, err);
                }
            }
        }
        if (at != size)
            throwByteError(path_, at, std::to_string(size - at) + " bytes after the last element the header declares");
    }

    const std::string& path_;
    std::string_view bytes_;
    LoadBudget& budget_;
    GeometryCount reserved_;
    Format format_ = Format::Ascii;
    std::vector<Element> elements_;
    std::size_t dataOffset_ = 0, dataLine_ = 0;
    int vertexElement_ = -1, faceElement_ = -1, faceList_ = -1;
    VertexLayout layout_;
    Mesh mesh_;
    LoadWarnings& warnings_;
    bool repairNormals_ = false; // a stored normal may be a mark (normal_repair.h)
    std::uint64_t faceCount_ = 0; // faces seen, for the warnings' places
    std::vector<glm::vec3> facePositions_;
    std::vector<std::array<std::uint32_t, 3>> faceTriangles_;
    std::optional<Range> range_;
    std::uint64_t trianglesSeen_ = 0;
};

} // namespace

Mesh loadPlyBytes(std::string_view bytes, const std::string& name, LoadContext& context)
{
    return PlyParser(bytes, name, context.budget(), context.warnings()).parse();
}

std::optional<std::uint64_t> countPlyTriangles(std::string_view bytes, const std::string& name, LoadContext& context)
{
    // The count pass's warnings are the range pass's again: counted apart
    // (strict still fails here, as one process would).
    LoadWarnings countPass(nullptr, context.options().strict);
    if (!PlyParser(bytes, name, context.budget(), countPass).headerHasNormals()) return std::nullopt;
    PlyParser parser(bytes, name, context.budget(), countPass);
    parser.setRange({0, 0});
    try {
        parser.parse();
    } catch (const Error&) {
        if (parser.needsEveryFace()) return std::nullopt; // normals to repair: read whole
        throw;
    }
    return parser.trianglesInFile();
}

Mesh loadPlyTriangleRange(std::string_view bytes, const std::string& name, LoadContext& context, std::uint64_t first,
                          std::uint64_t count)
{
    PlyParser parser(bytes, name, context.budget(), context.warnings());
    parser.setRange({first, count});
    return parser.parse();
}

} // namespace phongrast
