mps_application(toVTK SOURCES toVTK.cpp LIBS mpsVtk)
