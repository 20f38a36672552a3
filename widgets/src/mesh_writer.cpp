#include "human/widgets/mesh_writer.h"

#include <vtkNew.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>

#include "human/io.h"
#include "human/mesh_export.h"
#include "png_output.h"
#include "polydata.h"

namespace human::widgets {
namespace {

std::string extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

std::string vtpBytes(const human::Mesh& mesh) {
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(toPolyData(mesh));
  writer->SetDataModeToAppended();
  writer->SetCompressorTypeToZLib();
  writer->WriteToOutputStringOn();
  if (!writer->Write()) throw OutputError("VTK could not encode the mesh as .vtp");
  return writer->GetOutputString();
}

}  // namespace

bool isMeshFormat(const std::string& path) {
  const std::string e = extension(path);
  return e == "obj" || e == "stl" || e == "ply" || e == "vtp" || e == "glb";
}

void writeMesh(const human::Mesh& mesh, const human::Body& body, const std::string& path) {
  const std::string e = extension(path);
  std::string bytes;
  if (e == "obj") {
    bytes = human::objText(mesh, body);
  } else if (e == "stl") {
    bytes = human::stlBytes(mesh, body);
  } else if (e == "ply") {
    bytes = human::plyBytes(mesh, body);
  } else if (e == "glb") {
    bytes = human::glbBytes(mesh, body);
  } else if (e == "vtp") {
    bytes = vtpBytes(mesh);
  } else {
    throw OutputError(path + ": unknown mesh format '." + e +
                      "' (known: .obj, .stl, .ply, .vtp, .glb)");
  }
  try {
    human::writeFileAtomically(path, bytes);
  } catch (const std::exception& x) {
    throw OutputError(x.what());
  }
}

}  // namespace human::widgets
