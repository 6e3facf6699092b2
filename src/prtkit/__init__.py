"""prtkit: precomputed radiance transfer toolkit (Sloan, "Precomputed Lighting: Theory and Practice").

Layers, each importing only those below it:
    sh        spherical-harmonic math
    io        file formats (images, probes, meshes, .prt, .prtc)
    lighting  light probes and analytic lights projected to SH
    scene     scenes, meshes and ray casting (Embree)
    bake      the transport simulator (diffuse PRT)
    compress  clustered PCA
    render    relighting and the CPU renderer
    export    glTF and engine formats; viewer: the web viewer
    cli       the `prtkit` command
"""

__version__ = "0.1.0"
