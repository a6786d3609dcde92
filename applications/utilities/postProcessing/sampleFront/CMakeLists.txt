mps_application(sampleFront SOURCES sampleFront.cpp LIBS mpsSampling)
