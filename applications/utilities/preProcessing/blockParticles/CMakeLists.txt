mps_application(blockParticles SOURCES blockParticles.cpp LIBS mpsParticles)
