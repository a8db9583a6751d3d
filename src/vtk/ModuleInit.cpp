// The one translation unit that registers VTK's object-factory overrides.
// Without CMake nothing else does: vtkRenderWindow::New() would then return the
// abstract base class, which renders nothing and crashes on later calls.
// Keep these in exactly one file.
#include <vtkAutoInit.h>

VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);
VTK_MODULE_INIT(vtkInteractionStyle);
VTK_MODULE_INIT(vtkRenderingUI);
// rgl.postscript(): VTK's GL2PS exporter and the helper its OpenGL2 mappers
// and text actors draw into while it captures the scene.
VTK_MODULE_INIT(vtkRenderingGL2PSOpenGL2);
VTK_MODULE_INIT(vtkIOExportGL2PS);
