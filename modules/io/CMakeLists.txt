sf_add_module(io
  SOURCES
    AtomicFile.cpp CloudConsistency.cpp CloudValidation.cpp FileBuffer.cpp ObjReader.cpp
    ObjWriter.cpp PageFaults.cpp PartsFile.cpp PcdReader.cpp PlyHeader.cpp PlyReader.cpp PlyType.cpp
    PlyWriter.cpp ScanReader.cpp SizeLimits.cpp StlReader.cpp StlWriter.cpp SurfaceSampler.cpp TextCursor.cpp
    UnitDetection.cpp XyzReader.cpp
  PUBLIC_DEPS sf::core)
