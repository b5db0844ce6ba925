sf_add_module(phantom
  SOURCES PhantomSizes.cpp PchipCurve.cpp MeshSlicer.cpp ConvexHullGirth.cpp TorsoShape.cpp
          TubeShape.cpp SuperEllipsoid.cpp SurfaceMesher.cpp FrontalGap.cpp PhantomBody.cpp
          PhantomScan.cpp PopulationSampler.cpp ScanDegrader.cpp
  PUBLIC_DEPS sf::core)
sf_add_benchmark(bench_phantom SOURCES bench/BenchPhantom.cpp DEPS sf::phantom)
