sf_add_test(test_io
  SOURCES
    IoTestSupport.cpp TestAtomicFile.cpp TestFileBuffer.cpp TestFuzzRegressions.cpp TestObjFormat.cpp TestPartsFile.cpp TestPcdReader.cpp
    TestPlyReader.cpp TestPlyWriter.cpp TestScanReader.cpp TestStlFormat.cpp TestUnitDetection.cpp
    TestSurfaceSampler.cpp TestXyzReader.cpp
  DEPS sf::io
  LABELS unit)
