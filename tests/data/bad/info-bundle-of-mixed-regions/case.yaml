what: "manifest.json and terrain.bt of a region in UTM 49N beside the layers.tif of another in UTM 31N"
command: ["{deroa}", "map", "info", "mixed.map"]
exit: 1
stderr: ["mixed.map/manifest.json: states a grid of 10 x 10 cells of 100 m from (800000, 3801000), WGS 84 / UTM zone 49N (EPSG:32649)", "but mixed.map/layers.tif has 10 x 10 cells of 100 m from (380000, 4701000), WGS 84 / UTM zone 31N (EPSG:32631)", "different bundles"]
