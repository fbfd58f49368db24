#pragma once
/// Reading triangle meshes from files into SI (metres).
///
/// Formats: binary and ASCII STL, OBJ, OFF and PLY by readers of our own (assimp 5.2 hung,
/// aborted, read out of bounds or leaked on malformed files of these formats:
/// tools/fuzz/crashes/); 3MF through assimp 5.2, only after libzip has read every part of the
/// package to its end (stored or deflated, Zip64 or not, with or without data descriptors) with
/// its CRC-32 checked and its root relationship names a model part that exists
/// (meshes/io/format_precheck.hpp), the parts then handed to assimp as a plain zip; assimp's output is checked (face indices in range) before use. A file is binary STL exactly when its size is 84 + 50·n bytes, n being the
/// triangle count stored at byte 80 (SolidWorks writes binary files whose 80-byte header starts
/// with "solid", so the first bytes prove nothing). A binary header that claims more (or fewer)
/// triangles than the file holds is refused before anything is allocated.
///
/// Units: STL, OBJ, PLY and OFF store none, so the caller says which (ReadOptions::units); the
/// default is millimetres (what slicers and most CAD exports assume). 3MF stores its unit
/// (`<model unit="millimeter">`, default millimetre per the 3MF core spec), which is used when
/// the caller gives none; a caller's unit that contradicts the unit the file states is an error
/// naming both (a 3MF without a unit attribute takes the caller's unit, noted).
///
/// What the reader does to the data, and reports in MeshFileInfo::notes:
///  - vertices with bit-identical coordinates are merged (STL stores each triangle's corners
///    separately); this changes no volume, it only makes the topology visible to the checks;
///  - polygons with more than three corners (OBJ/OFF/PLY quads) are split as fans and counted;
///    non-planar ones are counted separately, since their triangulation picks a surface;
///  - the objects of a multi-object file are concatenated (each is listed with its name and
///    triangle count) unless ReadOptions::object selects one;
///  - points and lines (no area) are dropped and counted.
/// Near-coincident vertices are NOT merged (that could change the volume): check_mesh()
/// reports them.
///
/// Errors (all blue::InputError, message starting with the path): missing or unreadable file,
/// empty file, a binary STL whose header count disagrees with the file size, a truncated
/// file, NaN or infinite coordinates (naming the triangle or vertex), a file with no triangles,
/// more than 500 million triangles, an unknown extension, an unknown object name, and any
/// assimp import error (its message quoted).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "meshes/mesh.hpp"

namespace blue::meshes {

/// Length unit of the coordinates stored in a mesh file.
enum class LengthUnit { millimetre, metre, inch };

/// Metres per unit: 1e-3, 1, 0.0254 (exact, by the 1959 international inch).
double metres_per_unit(LengthUnit unit);
/// "mm", "m", "in".
const char* to_string(LengthUnit unit);
/// Parses "mm" | "m" | "in" (also "millimeter(s)", "millimetre(s)", "meter(s)", "metre(s)",
/// "inch(es)", case-insensitive). Throws InputError "<where> = <text>: must be mm, m or in".
LengthUnit parse_length_unit(const std::string& text, const std::string& where);

/// Largest mesh file read (1 GiB): checked from the file's size before it is opened, so a
/// 2 GB file is refused unread.
inline constexpr std::uint64_t kMaxMeshFileBytes = 1ull << 30;
/// Most triangles one mesh may have (10 million, about 1.6 GB once read and checked): a
/// printed part of a small robot needs a few hundred thousand.
inline constexpr std::size_t kMaxMeshTriangles = 10000000;

/// Options of read_mesh().
struct ReadOptions {
  /// Unit of the file's coordinates. Empty: millimetres, or the unit a 3MF file declares.
  /// A 3MF whose model states a different unit (unit="centimeter" with units = mm) is refused:
  /// the caller's unit and the file's contradict each other (InputError naming both).
  std::optional<LengthUnit> units;
  /// Where `units` was given, for messages ("--units", "bodies.r_shin.parts[0].units").
  std::string units_field = "units";
  /// Keep only the object (OBJ `o`/`g`, assimp mesh or node) with this name; empty = all.
  std::string object;
  /// Read binary STL through assimp instead of the fast path (benchmarks, cross-checks).
  bool assimp_for_binary_stl = false;
};

/// What read_mesh() found and did.
struct MeshFileInfo {
  std::string path;
  std::string format;              ///< "binary STL", "ASCII STL", "OBJ", "PLY", "OFF", "3MF"
  std::string unit = "mm";         ///< the unit applied ("mm", "m", "in"; 3MF also "cm", ...)
  double metres_per_unit = 1e-3;   ///< scale applied to the file's coordinates
  std::string unit_source;         ///< "default for STL (no unit stored)", "given", ...
  std::size_t triangles = 0;       ///< triangles in the returned mesh
  std::size_t file_vertices = 0;   ///< vertices before the exact merge
  std::size_t merged_vertices = 0; ///< vertices removed by the bit-identical merge
  std::size_t polygons_triangulated = 0;  ///< faces with > 3 corners split by assimp
  std::size_t nonplanar_polygons = 0;     ///< of those, the ones that were not planar
  std::size_t dropped_points_lines = 0;   ///< point/line primitives dropped
  /// Binary STL: triangles whose stored normal is non-zero and points more than 90 degrees
  /// away from the normal given by the vertex order (the vertex order is what counts).
  std::size_t normal_mismatches = 0;
  std::size_t zero_stored_normals = 0;    ///< binary STL: stored normal (0,0,0)
  std::string header;                     ///< binary STL: the 80-byte header, printable part
  std::vector<std::string> objects;       ///< "name: N triangles" for each object in the file
  std::vector<std::string> notes;         ///< one line per thing the reader did or noticed
};

/// A mesh read from a file and the reader's account of it.
struct MeshFile {
  TriangleMesh mesh;  ///< vertices in metres
  MeshFileInfo info;
};

/// Reads `path` (format by extension: .stl .obj .ply .off .3mf, case-insensitive). See the
/// top of this header for units, what is done to the data, and the errors thrown.
MeshFile read_mesh(const std::string& path, const ReadOptions& options = {});

/// Reads binary STL bytes (the whole file in memory) with the fast path; `name` is used in
/// messages. Throws InputError as read_mesh() does. Exposed for tests and the benchmark.
MeshFile read_binary_stl(const std::string& bytes, const std::string& name, LengthUnit unit);

/// Reads ASCII STL text (the whole file in memory) with the reader of our own
/// (meshes/io/ascii_stl.cpp: strict grammar, line numbers in errors, NaN/inf refused, several
/// solids concatenated unless `object` names one). Throws InputError as read_mesh() does.
MeshFile read_ascii_stl(const std::string& text, const std::string& name, LengthUnit unit,
                        const std::string& object = "");

/// Reads OFF text (Geomview's Object File Format) with the reader of our own
/// (meshes/io/off.cpp: polygons split as fans and counted, indices and counts checked, line
/// numbers in errors). Throws InputError as read_mesh() does.
MeshFile read_off(const std::string& text, const std::string& name, LengthUnit unit);

/// Reads Wavefront OBJ text with the reader of our own (meshes/io/obj.cpp: v and f statements,
/// objects by `o` or `g` name, polygons split as fans, indices checked, line numbers in errors).
/// Throws InputError as read_mesh() does.
MeshFile read_obj(const std::string& text, const std::string& name, LengthUnit unit,
                  const std::string& object = "");

/// True when `size` bytes with header count `count` is a well-formed binary STL length
/// (size == 84 + 50·count, computed without overflow).
bool is_binary_stl_size(std::uint64_t size, std::uint32_t count);

/// Merges vertices with bit-identical coordinates in place and returns how many were removed.
/// Face indices are remapped; no face is removed (degenerate faces are check_mesh()'s job).
std::size_t merge_identical_vertices(TriangleMesh& mesh);

}  // namespace blue::meshes
