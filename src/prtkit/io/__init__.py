"""File formats: images and light probes, meshes, .prt transfer files, .prtc compressed transfer, coefficients."""
