# Help of Grove's Processing algorithms (English), keyed by algorithm id (grove:<id>).
#
# As QGIS's own algorithms keep theirs (processing/algs/help/qgis.yaml): the
# text is HTML, shown by the algorithm dialog and `qgis_process help`.  Folded
# scalars (>-): a line break is a space.  scripts/i18n.py hands every entry to
# the translators (context: the algorithm's class name, e.g. CsfGroundAlgorithm),
# scripts/build_docs.py writes docs/algorithms.md from it, and
# tests/test_help.py checks that every algorithm has an entry and every
# parameter is described.
canopyheight: >-
  <p>Builds three aligned rasters from a classified point cloud: the terrain (DTM), the surface (DSM)
  and the canopy height above the terrain (nDSM, <i>DSM - DTM</i>), as in Kattenborn et al. (2014)
  for palm detection. The canopy height model is the input of <i>Detect trees by pouring</i>.</p><h3>Parameters</h3><dl><dt>Input
  point cloud</dt><dd>A classified .las/.laz file: ground must be in class 2 (or the classes of <i>Ground
  classes</i>), unless a terrain model is given (below). A cloud without ground points is refused:
  classify it first with <i>Classify ground (cloth simulation)</i>. The CRS must be projected.</dd><dt>Resolution (m, default 0.25)</dt><dd>Cell
  size of all three rasters. The grid is snapped to multiples of it, so rasters of neighbouring tiles
  and other flights align cell for cell. 0.25 m suits UAV photogrammetry (100+ points/m²); use 0.5-1
  m for sparse airborne lidar.</dd><dt>Ground classes (default "2")</dt><dd>Comma-separated classes
  that are ground.</dd><dt>Excluded classes (default "7,18")</dt><dd>Classes ignored everywhere (low
  and high noise). Withheld points are ignored too.</dd><dt>DSM classes (optional)</dt><dd>Only these
  classes build the surface, for example "5" (palms after a classification) so that undergrowth and
  other vegetation do not appear in the canopy height. Empty: every non-excluded point.</dd><dt>DTM
  method (default TIN)</dt><dd><i>TIN</i>: linear interpolation on the Delaunay triangulation of the
  ground points (exact at the points, no overshoot). <i>IDW</i>: inverse-distance weighting of the
  8 nearest ground points (power 2), smoother on noisy ground. Before either, ground points are averaged
  per 0.5 m cell (or per cell when coarser).</dd><dt>Terrain model to measure from instead of the
  ground points (TERRAIN; optional raster)</dt><dd>A terrain raster you already have (a survey DTM,
  the national elevation model, the DTM of an earlier flight), in the cloud's CRS and height unit,
  north or south up: the canopy height is measured from it, interpolated bilinearly between its cell
  centres at each cell's centre (up to the raster's edge; a nodata cell is left out of the weighting),
  and the cloud needs no ground points (the DTM method and the ground classes are not used). Only the
  window over the cloud is read, with the band's scale and offset; cells it does not cover are nodata,
  and the log says how many. Band 1 is read; a raster in another CRS is refused (reproject it with
  <i>Warp</i>); the same CRS written another way (an EPSG code and a WKT) is accepted.</dd></dl><h3>Method</h3><p><b>DSM</b>: the highest point
  per cell. <b>Gaps</b>: empty cells inside the data's footprint (sparse lidar between returns, photogrammetric
  holes over low-texture patches) are filled from their rim inwards by ring means (each empty cell
  takes the mean of its filled neighbours, repeatedly), which never overshoots the surrounding heights.
  The footprint is the area covered by points, closed over gaps up to 2 m and with enclosed holes
  filled; outside it all rasters are nodata. With DSM classes, cells holding only other points are
  bare (canopy height 0). <b>Edges</b>: outside the convex hull of the ground points the TIN is extended
  by IDW of the nearest ground points, a weighted mean of real ground heights, so the DTM never takes
  wild values at the edges. <b>nDSM</b>: DSM - DTM with negative values clamped to 0.</p><h3>Outputs</h3><p>Float32
  GeoTIFFs (nodata -9999) in the cloud's CRS: the canopy height model (styled with a height ramp),
  optionally the terrain model (DTM) and the surface model (DSM), in absolute heights; the number
  of ground points used (GROUND_COUNT; 0 with a terrain model), of filled DSM cells (FILLED_CELLS) and
  the highest canopy (MAX_HEIGHT, m).</p><p>Reference: Kattenborn, T., Sperlich, M., Bataua, K. & Koch, B. (2014), Automatic single
  palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives
  XL-3, 139-144.</p>
classifyground: >-
  <p>Separates ground from off-ground points with one parameter set for every scene: airborne lidar
  of towns, forests and steep slopes as well as dense UAV photogrammetry of orchards and plantations
  (no ground under the canopy). Points near the terrain surface are ground (class 2), all others
  off-ground (class 1); every point gets its signed height above the terrain in the float32 extra
  dimension <b>HeightAboveGround</b> (in the unit of the cloud's z). Noise (7, 18) and withheld points
  are left out and keep their class. Unlike <i>Classify ground (cloth simulation)</i> there is no scene
  to choose: every parameter is optional to touch.</p><h3>Method</h3><p>A slope-thresholded progressive
  morphological filter after SMRF (Pingel, Clarke &amp; McBride 2013): the lowest points of a grid are
  opened with growing windows and cells whose height drops by more than the slope times the window are
  objects; the terrain under objects is interpolated (harmonic membrane), and a point is ground when
  it lies within the threshold of the surface, plus an allowance for the surface's slope. Grove's changes
  make one parameter set work from 0.2 to several thousand points per m²: robust cell lows (the 1 %
  quantile, so low blunders of photogrammetry do not pin the surface), two low-outlier tests, planes
  fitted near the edges so that terrain rising towards the edge is not cut, the cell lows moved to
  the cell centres along the slope, and a slope allowance capped at the local point spacing.</p><h3>Parameters</h3><dl><dt>Input
  point cloud</dt><dd>A .las or .laz file (LAS 1.0-1.4, any point format) in a projected CRS.</dd><dt>Grid
  cell (CELL_SIZE; m, advanced, default 1.5)</dt><dd>Resolution of the terrain grid.</dd><dt>Terrain
  slope tolerated by the opening (SLOPE; rise over run, advanced, default 0.15)</dt><dd>Higher keeps
  more relief (terraces, embankments) and more low objects.</dd><dt>Largest object radius (WINDOW;
  m, advanced, default 24)</dt><dd>Half the width of the largest building or crown to remove.</dd><dt>Ground
  threshold (THRESHOLD; m, advanced, default 0.5)</dt><dd>Points within this height of the surface (plus
  the slope allowance) are ground.</dd><dt>Slope allowance (SLOPE_SCALE; m, advanced, default 1.25)</dt><dd>On
  sloped terrain the tolerance grows by the slope times the smaller of this and the local point spacing
  (a horizontal uncertainty).</dd></dl><h3>Outputs</h3><p>The classified point cloud (every point, in
  the same order, every other dimension, VLR and the CRS unchanged), optionally the <b>terrain model
  (DTM)</b> as a GeoTIFF at the grid cell, and the numbers of ground (GROUND_COUNT) and off-ground
  (OFFGROUND_COUNT) points.</p><h3>Accuracy</h3><p>ISPRS filter-test samples 11-71 (8 of the 15),
  one parameter set: total error 3.99 % on average when each sample is classified with the parameters
  chosen on the other seven (leave-one-out; the official CSF's best single set: 13.6 %), 3.35 % with
  the defaults, which were chosen on all eight. Under the canopy of generated orchards and plantations
  (validation scenes) the terrain is 0.02-0.14 m from the truth, also on 20-45 % slopes, where a 2 m
  cloth hangs metres below. The edge planes are fitted to the cells next to each edge, so ground that
  rises or falls in waves up to the edge of a clipped plot is followed there (on a generated orchard
  with 10 m of rolling relief the terrain within 4 m of the edges lay 0.3-3.5 m too low while they
  were fitted 12-37 m in). See docs/accuracy.md.</p><p>Reference: Pingel, T. J., Clarke, K. C. &amp;
  McBride, W. A. (2013), An improved simple morphological filter for the terrain classification of
  airborne LIDAR data, ISPRS Journal of Photogrammetry and Remote Sensing 77, 21-30.</p>
classifymultiscale: >-
  <p>Classifies every point with a model made by <i>Train multi-scale point classifier</i> (grove:trainmultiscale):
  the eigenvalues of the neighbourhood of each point at the model's scales say how linear, planar
  or volumetric the cloud is around it, and the model turns that into a class (CANUPO, Brodu &amp;
  Lague 2012). Afterwards small clusters of one class, for example bits of "ground" in crowns, are
  handed to the next best class, as in the palm paper.</p><h3>Parameters</h3><dl><dt>Input point cloud</dt><dd>A
  .las/.laz file. Noise (7, 18) and withheld points keep their class and take no part. Its density
  should be similar to the training clouds' (voxel-filter both the same way, e.g. 0.1 m).</dd><dt>Model
  file</dt><dd>The .json model (a random-forest model also needs its .npz beside it). Models of another
  format version or feature definition, and edited or damaged files, are refused with an explanation.</dd><dt>Smoothing
  cell (m, default 1.0)</dt><dd>Point-wise class probabilities are noisy, while neighbouring points
  mostly belong to the same object: each point takes the mean probabilities of the points in its cell
  and the 26 cells around it (a box three cells wide). 1 m made palm and broadleaf crowns homogeneous
  and raised the balanced accuracy on generated plantations from 0.93 to 0.97; use 0.3-0.5 m for small
  objects, 0 to turn it off.</dd><dt>Class to clean of small clusters (default 2, ground)</dt><dd>Connected
  clusters of this class smaller than the minimum extent are reassigned to the class with the next
  highest score. Use -1 for no cleaning. A class the model does not know is skipped with a warning.</dd><dt>Minimum
  cluster extent (m, default 0.5)</dt><dd>A cluster whose largest bounding-box side is below this
  is reassigned. 0 turns cleaning off.</dd><dt>Connectivity distance (m, advanced, default 0 = automatic)</dt><dd>Points
  of the class are put into cubes of this side; cubes sharing a face, edge or corner are connected.
  So points closer than the distance are always in one cluster. Automatic: the larger of half the
  minimum extent and three times the median spacing of the class's points.</dd><dt>Core point spacing
  (m, advanced, default 0 = every point)</dt><dd>With a spacing, features are computed only at a voxel-grid
  subsample of the cloud (one point per voxel of this size) and every point takes the class and confidence
  of its nearest core point. 0.1 m on a dense UAV cloud is several times faster at little cost in
  accuracy.</dd></dl><h3>Outputs</h3><p>The classified point cloud: every point in the same order
  with every other attribute unchanged, the classification set to the model's class codes and a float32
  extra dimension <b>Confidence</b>: the margin between the best and second-best class probability
  (0 on the boundary, 1 certain; 0 for noise and withheld points). <b>CLASSIFIED_COUNT</b>, <b>REASSIGNED_COUNT</b>
  (points moved by the cleaning) and <b>MEAN_CONFIDENCE</b>.</p><p>Reference: Brodu, N. &amp; Lague,
  D. (2012), ISPRS J. Photogramm. Remote Sens. 68, 121-134; Kattenborn, T. et al. (2014), Automatic
  single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives
  XL-3, 139-144.</p>
csfground: >-
  <p>Separates ground from off-ground points with the Cloth Simulation Filter (CSF): the cloud is
  turned upside down and a simulated cloth is dropped onto it. Where the cloth comes to rest it follows
  the terrain; points close to the cloth are ground (class 2), all others off-ground (class 1). Every
  point also gets its signed height above the cloth in the float32 extra dimension <b>HeightAboveGround</b>
  (m), which <i>Filter points by height above ground</i> and the orchard map use.</p><h3>Parameters</h3><dl><dt>Input
  point cloud</dt><dd>A .las or .laz file (LAS 1.0-1.4, any point format). Points classified as noise
  (7, 18) or flagged withheld are left out of the simulation and keep their class.</dd><dt>Scene</dt><dd>The
  cloth's rigidness. <i>Steep slope</i> (soft cloth) follows steep terrain and terraces; <i>Relief</i>
  (default) suits gently undulating orchards and plantations; <i>Flat</i> (stiff cloth) suits flat
  fields and bridges the dense canopy of hedgerows best. Same as in CloudCompare.</dd><dt>Cloth resolution
  (m, default 2.0)</dt><dd>Spacing of the cloth's particles. It must be larger than the largest gap
  in the ground below off-ground objects: about the width of a bush row or a crown. Smaller values
  follow small terrain detail but let the cloth sag into bushes; 0.5 m suits a second, fine pass after
  removing tall objects.</dd><dt>Classification threshold (m, default 0.5)</dt><dd>Points within this
  distance of the cloth are ground. Use 0.1-0.3 m for dense, precise photogrammetric or lidar clouds
  of short vegetation, 0.5 m for noisy clouds.</dd><dt>Maximum iterations (default 500)</dt><dd>The
  simulation stops earlier once the cloth moves less than 5 mm.</dd><dt>Time step (advanced, default
  0.65)</dt><dd>Gravity step of the simulation; rarely changed.</dd><dt>Slope smoothing (default off)</dt><dd>After
  the simulation, pulls large unsettled parts of the cloth onto the terrain where it is continuous
  (steep slopes, embankments). Turn it on for steep terrain.</dd></dl><h3>Outputs</h3><p>The classified
  point cloud (every point, in the same order, with every other dimension, VLR and the CRS unchanged),
  optionally the cloth surface as a GeoTIFF DTM at the cloth resolution, and the numbers of ground
  and off-ground points. A LAS 1.4 .laz input (point formats 6-10) written as .laz is not compressed
  again: only the classification and HeightAboveGround are encoded, and every other field is copied
  from the input as it is, which makes writing several times faster (with numba installed).</p><h3>Photogrammetry
  and lidar</h3><p>UAV photogrammetric clouds have no ground under dense canopy: keep the cloth resolution
  larger than the widest canopy. Lidar clouds with ground returns under trees allow finer cloths.</p><p>Reference:
  Zhang, W. et al. (2016), An easy-to-use airborne LiDAR data filtering method based on cloth simulation,
  Remote Sensing 8(6), 501. Grove's implementation follows the official CSF library step by step,
  in its sequential order, and gives the library's labels; unlike the library on several threads it
  is deterministic.</p>
detectionaccuracy: >-
  <p>Compares detected trees (for example from <i>Detect trees by pouring</i> or the palm inventory)
  with reference trees measured in the field or digitised, as in Kattenborn et al. (2014). Each detection
  is paired with at most one reference within the search radius, and each reference with at most one
  detection.</p><p><b>Matching</b> is optimal, not nearest-first: first the largest number of pairs,
  then, among those, the smallest total distance (Hungarian algorithm). Greedy nearest-first matching
  can lose pairs when a detection's nearest reference could have been matched elsewhere; this cannot.</p><h3>Parameters</h3><dl><dt>Detected
  trees</dt><dd>A point layer in a projected CRS (metres).</dd><dt>Height field of detected trees
  (optional)</dt><dd>A numeric field, e.g. <i>height</i>.</dd><dt>Reference trees</dt><dd>A point
  layer in any CRS; it is reprojected to the CRS of the detected trees.</dd><dt>Height field of reference
  trees (optional)</dt><dd>A numeric field. With both height fields the mean height difference is
  computed.</dd><dt>Search radius (m, default 2.0)</dt><dd>Largest distance of a pair; 2 m as in the
  paper. Use about a third of the typical tree spacing.</dd></dl><h3>Outputs</h3><p><b>Trees by status</b>:
  a point layer with every reference and every detected tree: <i>source</i> (reference / detected),
  <i>feature_id</i>, <i>status</i> (<b>detected</b>: part of a pair; <b>omission</b>: a reference
  without a detection; <b>commission</b>: a detection without a reference), <i>match_id</i> (feature
  id of the partner), <i>distance</i> (m), <i>dh</i> (detected minus reference height, m) and <i>height</i>.
  Optionally an HTML <b>accuracy report</b> with the numbers and a map of the trees coloured by status.</p><p>Numbers
  (also usable in models): N_REFERENCE, N_DETECTED, DETECTED (pairs), OMISSION, COMMISSION, OMISSION_PCT
  = omission / N_REFERENCE (%), COMMISSION_PCT = commission / N_DETECTED (%), MAPPING_ACCURACY = detected
  / (detected + omission + commission) as a fraction 0-1, MEAN_DH (m, detected minus reference, over
  pairs; negative = detections lower), MEAN_DPOS (m, over pairs).</p><p>Example: 615 references, 589
  detections and 557 pairs give omission 9.4 %, commission 5.4 % and mapping accuracy 0.861, the paper's
  100 m flight.</p><p>Reference: Kattenborn, T., Sperlich, M., Bataua, K. & Koch, B. (2014), Automatic
  single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives
  XL-3, 139-144.</p>
heightfilter: >-
  <p>Keeps the points whose height above ground lies between a minimum and a maximum, using the <b>HeightAboveGround</b>
  dimension written by <i>Classify ground (cloth simulation)</i> (grove:csfground). In the orchard-map
  method it runs between a coarse and a fine cloth simulation: it drops points more than 0.2 m below
  the coarse cloth (low outliers, reconstruction errors) and points higher than the ground robot (6
  m), which cannot obstruct it, so that the fine cloth is not pulled up by tree crowns or down by
  holes.</p><h3>Parameters</h3><dl><dt>Input point cloud</dt><dd>A .las/.laz cloud with the extra
  dimension HeightAboveGround (signed, m). Run grove:csfground first if it has none.</dd><dt>Minimum
  height above ground (m, default -0.2)</dt><dd>Points lower than this above the cloth are outside.
  Negative values allow for noise and terrain the cloth bridges; use -0.1 for precise lidar, -0.3
  to -0.5 for noisy photogrammetry.</dd><dt>Maximum height above ground (m, default 6.0)</dt><dd>Points
  higher than this are outside: the height of the robot plus a margin, or the top of what matters
  for the map.</dd><dt>Action (default: remove)</dt><dd><i>Remove</i> writes only the points inside
  the bounds. <i>Keep and classify as noise</i> writes every point and sets the class of the points
  outside to 7 (low noise) below the minimum and 18 (high noise) above the maximum; Grove's algorithms
  then ignore them.</dd></dl><h3>Outputs</h3><p>The filtered point cloud: every attribute, VLR and
  the CRS of the written points is unchanged (only the classification of the points outside changes
  with <i>classify</i>). <b>KEPT_COUNT</b> is the number of points inside the bounds, <b>REMOVED_COUNT</b>
  the number outside (removed, or flagged as noise). Points whose height is not a number (NaN) are
  kept.</p><p>Reference: Deriving precise orchard maps for unmanned ground vehicles from UAV images
  (two-pass CSF with a height filter); the heights come from the cloth simulation of Zhang, W. et
  al. (2016), Remote Sensing 8(6), 501.</p>
occupancygrid: >-
  <p>Turns a cloud classified into ground and off-ground points into a probabilistic occupancy grid
  for ground robots: a float32 GeoTIFF whose cells hold the probability (0 = driveable, 1 = obstacle)
  that the cell is occupied, styled white to black with unknown cells amber. The counts are
  accumulated chunk by chunk while the file is read, so memory is that of the grid, not of the cloud
  (100 million points and more work).</p><p><b>The posterior.</b> Each cell with <i>n</i> points of
  which <i>k</i> are off-ground gets the posterior mean E = (&alpha; + k) / (&alpha; + &beta; + n)
  of a Beta(&alpha;, &beta;) prior updated by its points. Cells without points are <i>unknown</i>
  (nodata), never 0 or 1.</p><p><b>Data-driven prior</b> (Grove's reading of the method's "the prior
  reflects the binomial distribution of the average points per cell in the categories off-ground and
  ground, weighted by the inverse average surface densities of the respective partial clouds"): over
  the C observed cells, an average cell holds N<sub>o</sub>/C off-ground and N<sub>g</sub>/C ground
  points; the off-ground and ground clouds have average densities N<sub>o</sub>/C<sub>o</sub> and
  N<sub>g</sub>/C<sub>g</sub> points per cell of their own footprints (C<sub>o</sub>, C<sub>g</sub>:
  cells holding at least one off-ground, resp. ground point). Dividing gives &alpha; = C<sub>o</sub>/C
  and &beta; = C<sub>g</sub>/C. The prior mean C<sub>o</sub>/(C<sub>o</sub>+C<sub>g</sub>) is the
  share of the area the obstacles cover, whatever the sampling density of each surface, and the prior
  weighs between one and two points.</p><p><b>Damping.</b> E = w&middot;k/n + (1&minus;w)&middot;&alpha;/(&alpha;+&beta;)
  with w = n/(n+&alpha;+&beta;): a cell seen by one or two points stays close to the prior mean (one
  stray point cannot make it certain), a cell with many points is decided by them.</p><h3>Parameters</h3><dl><dt>Input
  point cloud</dt><dd>A classified .las/.laz cloud, for example the output of grove:csfground.</dd><dt>Cell
  size (m, default 0.05)</dt><dd>The method uses 5 cm. Use cells holding a few points at least: about
  5-10 points per cell for dense UAV photogrammetry (2000 points/m&sup2; at 5 cm gives 5). Larger
  cells for sparse clouds. The grid's origin is snapped to multiples of the cell size so that maps
  of different flights and tiles align cell for cell.</dd><dt>Ground classes (default "2")</dt><dd>Comma
  list of the codes that mean ground; every other counted point is off-ground.</dd><dt>Ignored classes
  (default "7,18")</dt><dd>Codes not counted at all (noise). Withheld points are never counted.</dd><dt>Prior
  (default: data-driven)</dt><dd><i>Data-driven</i> as above; <i>uniform</i> Beta(1, 1); <i>manual</i>
  uses Alpha and Beta.</dd><dt>Alpha, Beta (manual prior, default 1)</dt><dd>Prior pseudo-counts of
  off-ground and ground points, both greater than 0. Their sum is how many points the prior weighs.</dd><dt>ROS
  free / occupied thresholds (FREE_THRESH, OCCUPIED_THRESH; advanced, defaults 0.196 / 0.65)</dt><dd>For
  the ROS map: cells with E below the free threshold are free (254), above the occupied threshold
  occupied (0), others and unknown cells 205. The defaults are map_server's; the free threshold must
  be lower than the occupied one.</dd></dl><h3>Outputs</h3><ul><li><b>Occupancy</b>: band 1 = E, nodata
  (NaN) where no point fell, in the input's CRS.</li><li><b>Counts</b> (optional): band 1 = n, band
  2 = k, band 3 = the posterior standard deviation &radic;(pq / ((p+q)&sup2;(p+q+1))), p = &alpha;+k,
  q = &beta;+n&minus;k.</li><li><b>ROS map</b> (optional .yaml): a map_server map (trinary mode) with
  a binary PGM of the same name beside it; origin = the lower-left corner, rows north-up as in the
  GeoTIFF. Load it with nav2's map_server: <code>ros2 run nav2_map_server map_server --ros-args -p
  yaml_filename:=map.yaml</code>.</li><li>ALPHA_USED, BETA_USED, COVERAGE (share of the grid's cells
  observed) and CELLS (cells in the grid).</li></ul><p>Grids too large for memory (e.g. 10 km at 5
  cm) are refused with their size: use a larger cell or tiles. The cell size is in metres and converted
  when the CRS is measured in feet; geographic CRSs (degrees) are refused. Clouds with fewer than
  2 points per observed cell get a warning with a suggested cell size.</p><p>Reference: Deriving precise
  orchard maps for unmanned ground vehicles from UAV images (5 cm Beta-posterior occupancy map; obstacles
  separated at about E = 0.40 with precision and recall over 0.97); occupancy grids after Elfes, A.
  (1989), Using occupancy grids for mobile robot perception and navigation, Computer 22(6), 46-57.</p>
orchardmap: >-
  <p>Runs the whole recipe of "Deriving precise orchard maps for unmanned ground vehicles from UAV
  images" on a UAV point cloud, with the paper's defaults, and writes a georeferenced probabilistic
  occupancy grid for ground robots:</p><ol><li>a coarse cloth simulation (scene <i>Relief</i>, 2.0
  m cloth) gives every point its height above the ground;</li><li>points more than 0.2 m below the
  cloth (outliers, holes) and above the robot's height (6 m) are dropped;</li><li>a fine cloth simulation
  (0.5 m cloth, 0.2 m class threshold) of the remaining points separates ground from off-ground (bushes,
  trunks, tall grass, obstacles);</li><li>a 5 cm grid of the posterior mean occupancy under a Beta
  prior.</li></ol><p>Before the coarse pass, gross low outliers (points more than 5 m below their
  10 m neighbourhood, which would pin the cloth down) are removed; they count as removed below. Lengths
  are in metres and converted when the CRS is in feet.</p><p>The cloud is read once; the intermediate
  clouds stay in memory. With the Grove refinement off and the cloth simulation as the ground under
  the height band it gives the same map as the graphical model <i>Orchard map (model)</i>, which chains grove:csfground, grove:heightfilter, grove:csfground and
  grove:occupancygrid and can be edited in the modeler.</p><p><b>The posterior.</b> Each cell with <i>n</i> points of which <i>k</i>
  are off-ground gets the posterior mean E = (&alpha; + k) / (&alpha; + &beta; + n) of a Beta(&alpha;,
  &beta;) prior updated by its points. Cells without points are <i>unknown</i> (nodata), never 0 or
  1.</p><p><b>Data-driven prior</b> (Grove's reading of the method's "the prior reflects the binomial
  distribution of the average points per cell in the categories off-ground and ground, weighted by
  the inverse average surface densities of the respective partial clouds"): over the C observed cells,
  an average cell holds N<sub>o</sub>/C off-ground and N<sub>g</sub>/C ground points; the off-ground
  and ground clouds have average densities N<sub>o</sub>/C<sub>o</sub> and N<sub>g</sub>/C<sub>g</sub>
  points per cell of their own footprints (C<sub>o</sub>, C<sub>g</sub>: cells holding at least one
  off-ground, resp. ground point). Dividing gives &alpha; = C<sub>o</sub>/C and &beta; = C<sub>g</sub>/C.
  The prior mean C<sub>o</sub>/(C<sub>o</sub>+C<sub>g</sub>) is the share of the area the obstacles
  cover, whatever the sampling density of each surface, and the prior weighs between one and two points.</p><p><b>Damping.</b>
  E = w&middot;k/n + (1&minus;w)&middot;&alpha;/(&alpha;+&beta;) with w = n/(n+&alpha;+&beta;): a
  cell seen by one or two points stays close to the prior mean (one stray point cannot make it certain),
  a cell with many points is decided by them.</p><h3>Parameters</h3><dl><dt>UAV point cloud</dt><dd>A
  .las/.laz cloud in a projected CRS, classified or not: its classes are replaced, except noise (7,
  18), which is left out like withheld points.</dd><dt>Ground under the height band (GROUND_METHOD; default
  1, adaptive)</dt><dd>How step 1 finds the ground that the height band is measured from: 1, the
  adaptive filter of <i>Classify ground (adaptive)</i> with its defaults, which follows sloped terrain
  where a 2 m cloth hangs below it (the coarse scene and resolution are then not used); 0, the paper's
  coarse cloth. The fine pass is a cloth simulation either way. On the 84 tuning scenes of the orchard
  family the adaptive ground was never worse than the coarse cloth (by at most 0.0002 in min(precision,
  recall)) and lifted a 3000 points/m&sup2; slope from 0.91 to 0.99.</dd><dt>Coarse scene (default Relief)</dt><dd>Cloth
  rigidness of both passes: Steep slope, Relief or Flat, as in grove:csfground. Flat suits flat orchards,
  Steep slope terraces.</dd><dt>Coarse cloth resolution (m, default 2.0)</dt><dd>Larger than the widest
  bush or crown, so that the coarse cloth does not sag into them.</dd><dt>Tolerance below the coarse
  cloth (m, default 0.2)</dt><dd>Points lower than this below the coarse cloth are dropped.</dd><dt>Maximum
  height above ground (m, default 6.0)</dt><dd>Points higher than this above the coarse cloth are
  dropped: the robot drives under them.</dd><dt>Fine cloth resolution (m, default 0.5)</dt><dd>Follows
  the terrain between the rows closely.</dd><dt>Fine classification threshold (m, default 0.2)</dt><dd>Points
  higher than this above the fine cloth are off-ground: the smallest obstacle height that matters
  for the robot. Grass taller than this counts as obstacle (with the refinement, only where something
  within 0.4 m reaches the minimum obstacle height, below).</dd><dt>Cell size (m, default 0.05)</dt><dd>Map
  resolution; see grove:occupancygrid.</dd><dt>Prior (default: data-driven)</dt><dd>As in grove:occupancygrid.</dd><dt>Alpha,
  Beta (advanced, manual prior, default 1)</dt><dd>The prior's pseudo-counts of off-ground and ground
  points, as in grove:occupancygrid.</dd><dt>Grove refinement (advanced, default on)</dt><dd>The fine
  cloth is slope-smoothed (CSF's post-processing), so that it settles on raised flat surfaces such
  as patches of tall grass instead of bridging under them, which would turn the grass into an obstacle.
  Smoothing can also lift the cloth onto gently rounded low bushes, so the same cloth before smoothing
  keeps a vote: a point is off-ground when it is more than the fine threshold above the smoothed cloth
  <i>or</i> 0.5 m or more above the plain one. And a ground point lying the fine threshold (0.2 m) or more
  below an off-ground point of its own map cell counts as off-ground: it is the foot of a bush wall or
  lies under a canopy, not driveable ground. The five settings below also belong to the refinement. Off:
  the paper's rule, cloths and prior, off-ground when |height above the plain fine cloth| &ge; the fine
  threshold; with GROUND_METHOD 0 exactly what the graphical model computes. On the orchard family of docs/accuracy.md the
  paper's rule falls to min(precision, recall) 0.33 in alleys of tall grass; with the refinement the worst
  member scores 0.87-0.93.</dd><dt>Remove the site's mean tilt before the cloths (DETREND; with the
  refinement, advanced, default on)</dt><dd>A plane fitted through the low points of every 2 m column is
  subtracted before both cloth simulations and added back afterwards, so heights above the ground keep
  their meaning. A cloth dropped onto a 15-25 % slope hangs metres below the uphill part of the cloud and
  makes the ground there an obstacle; with the tilt removed, such slopes map as well as flat sites
  (min(P, R) 0.66-0.78 before, 0.97-0.99 after, measured with the fine cloth over the elevations; with
  FLATTEN, below, the fine cloth meets a flat cloud anyway and the tilt's removal matters for the ground
  under the band only). Tilts under 2 % are left alone, so nearly flat sites get exactly the method's
  cloths. The log says when a tilt was removed.</dd><dt>Fine cloth over the heights
  above the band's ground (FLATTEN; with the refinement, advanced, default on)</dt><dd>The fine cloth
  is simulated over the kept points' heights above the ground under the height band instead of their
  elevations, so it meets a flat cloud whatever the terrain. Over the elevations, on rolling ground
  the cloth bridges hollows and cuts crests (removing the mean tilt does not help there), and it
  starts at the lowest kept point, so where the ground lies higher it falls farther and lands
  harder. On the orchard family's validation scenes the worst orchard on rolling ground rose from
  min(P, R) 0.62-0.65 to 0.97-0.99, and the family's worst case moved by &minus;0.003 to +0.013 (low
  bushes in tall grass, the hardest member either way); on a hillier copy of the family (8 times the
  relief) the worst scene rose from 0.47-0.51 to 0.87-0.89. In tiles it also makes every tile's fine
  cloth start where one run's over the whole area does.</dd><dt>Neighbourhood prior
  strength (NEIGHBOURHOOD; points, with the refinement, advanced, default 3, 0 = off)</dt><dd>At 600
  points/m&sup2; a 5 cm cell holds one or two points and says little by itself: a bush cell whose only
  point is a ground point seen through the foliage reads as free. With a strength s &gt; 0 each cell's prior
  is the posterior of its eight neighbours' pooled counts (m), weighing as s points: E = (s&middot;m + k) /
  (s + n). Cells without points stay unknown. It raises the worst case of sparse clouds by up to 0.06 and
  leaves dense ones (8 and more points per cell) practically unchanged. 3 (before: 1) was chosen with the
  side rule on the orchard family's tuning scenes; on its validation scenes it lifts the worst case at
  600 points/m&sup2; from 0.868 to 0.885. 0 is the method's per-cell prior.</dd><dt>Obstacle sides (SIDE_STEP; m, with the refinement, advanced, default 0.1, 0 = off)</dt><dd>The
  smoothed cloth that settles on tall grass also climbs the rounded sides of low bushes standing in
  it, so a ring of cells around each such bush reads driveable. A cell beside an obstacle cell (one
  with at least half of its points off-ground) whose highest point stands this much or more above
  its own highest point lies on that obstacle's side: its points 0.15 m or more above the ground,
  where the smoothed cloth lies 0.3 m or more above the ground (it has climbed onto something),
  count as off-ground. Bare ground beside a bush, and the foot of tall bushes the cloth does not
  climb, are left alone. On the orchard family's validation scenes (docs/accuracy.md) it lifts the
  worst member, low bushes in tall grass, by 0.018-0.025 in min(precision, recall) at every density
  (1500 points/m&sup2;: 0.882 to 0.907); at each scene's best threshold no member's worst case falls
  by more than 0.002.</dd><dt>Low vegetation: minimum obstacle height (MIN_OBSTACLE_HEIGHT; m, with
  the refinement, advanced, default 0.55, 0 = off)</dt><dd>Grass and weeds are driveable: a point
  counts as an obstacle only where some point within 0.4 m of its map cell stands this high or more
  above the ground under the height band. Rough weeds that the fine cloth bridges under, and smooth
  ones it cuts through, otherwise read as obstacles across whole alleys; a bush, a trunk or a post
  reaches above this height within 0.4 m of each of its cells, so its rims and see-through parts stay
  obstacles. Chosen by the worst case on the orchard family's tuning seeds and on 15 scenes of an
  independent generator (weeds 0.35-0.8 m tall, bushes from 0.65 m); validated on scenes neither was
  chosen on: the independent generator's worst scene rose from min(precision, recall) 0.672 to 0.713
  (median 0.940 to 0.947) and no scene of the family fell by more than 0.002 (docs/accuracy.md). Obstacles lower than
  this everywhere within 0.4 m (stones, low stakes, seedlings) become driveable: set 0 where they
  matter. Weeds taller than this remain obstacles.</dd><dt>ROS free / occupied
  thresholds (FREE_THRESH, OCCUPIED_THRESH; advanced, defaults 0.196 / 0.65)</dt><dd>For the ROS map,
  as in grove:occupancygrid.</dd></dl><h3>Outputs</h3><ul><li><b>Occupancy map</b>: float32 GeoTIFF,
  band 1 = posterior mean E (0 driveable to 1 obstacle), nodata where no point fell, in the input's
  CRS, the origin snapped to the cell size; styled white to black.</li><li><b>Classified point cloud</b>
  (optional): the points kept by the height filter, classified as in the map (2 ground, 1 off-ground;
  noise keeps its class), with HeightAboveGround above the (smoothed) fine cloth; every other attribute
  unchanged.</li><li><b>Counts</b> (optional): n, k and the posterior standard deviation.</li><li><b>ROS
  map</b> (optional): map_server YAML + PGM, as in grove:occupancygrid.</li><li>Numbers: KEPT_COUNT,
  REMOVED_COUNT (height filter), GROUND_COUNT, OFFGROUND_COUNT (fine pass), ALPHA_USED, BETA_USED,
  COVERAGE, CELLS.</li></ul><p>Caveats: photogrammetry sees no ground under dense bushes; those cells
  are decided by the bush points above them. Grass and weeds taller than the minimum obstacle height
  (0.55 m) are obstacles. Bushes
  of about 1 m or less standing in grass of 0.3 m or more are the hardest case: both cloths rest on the
  grass, the bush stands only 0.35-0.65 m above them, and parts of it can read as free (the side
  rule gives back most of their rims, not the grass tops the plain cloth's vote calls obstacles). The
  published map separates obstacles from driveable ground at E = 0.4013 with precision and recall
  above 0.97; check yours with <i>Evaluate map against labelled areas</i>.</p><p>References: Deriving
  precise orchard maps for unmanned ground vehicles from UAV images (the method and its defaults);
  Zhang, W. et al. (2016), An easy-to-use airborne LiDAR data filtering method based on cloth simulation,
  Remote Sensing 8(6), 501 (CSF); Elfes, A. (1989), Using occupancy grids for mobile robot perception
  and navigation, Computer 22(6), 46-57.</p>
palminventory: >-
  <p>Maps single palms (position, height, crown) from a UAV photogrammetric point cloud in one run,
  following Kattenborn et al. (2014):</p><ol><li><b>ground</b>: the cloud's class-2 points when it
  has them, otherwise a cloth simulation (as <i>Classify ground</i>, 2 m cloth, scene relief, class
  threshold 0.3 m); with a trained classifier (<i>Model</i>) every point is classified, ground clusters
  smaller than 0.5 m are removed and only palm points (class 5) build the surface, so undergrowth
  and broadleaf trees are left out;</li><li><b>canopy height model</b> at 0.25 m (as <i>Canopy height
  model</i>);</li><li><b>trees</b> by pouring with ray-based crown correction (as <i>Detect trees
  by pouring</i>) with palm defaults that scale themselves to the plantation: the <b>crown spacing</b>
  <i>s</i> is estimated from the canopy height model, the smoothing and the windows follow it, the
  maxima of one crown (frond arches, a flat top, a spear) are merged when their union is round, and
  <b>blob markers</b> keep touching crowns apart. The positions are taken on the surface (canopy
  height plus terrain), so a slope does not pull them downhill.</li></ol><p>The clouds stay in memory; progress shows the current
  step and Cancel stops within a fraction of a second without writing anything.</p><h3>Parameters</h3><dl><dt>Input
  point cloud</dt><dd>A .las/.laz file in a projected CRS (metres), classified or not.</dd><dt>Resolution
  (m, default 0.25)</dt><dd>Cell size of the canopy height model.</dd><dt>Voxel size (m, default 0.1;
  0 = off)</dt><dd>The cloud is first thinned to one point per voxel, as in the paper: an even density
  and faster steps, at most a few centimetres lower canopy.</dd><dt>Ground (GROUND_METHOD; default 0, cloth simulation)</dt><dd>When
  the cloud has no ground class and no model is given: 0, the paper's cloth simulation (2 m cloth, scene
  relief, class threshold 0.3 m); 1, the adaptive filter of <i>Classify ground (adaptive)</i>, which
  follows slopes and terraces. The cloth hangs below 15-25° slopes, which TERRAIN_CHECK corrects for
  the heights; the adaptive filter took a closed canopy of interlocking crowns for ground in one scene of
  144 unclassified generated plantations.</dd><dt>Check the cloth's terrain for the heights (TERRAIN_CHECK;
  advanced, default on)</dt><dd>With the cloth simulation (GROUND_METHOD 0 on a cloud without ground
  points), the palms are found on the cloth's canopy heights, but their heights, and the canopy height
  model written, are measured against the cloth's terrain raised where a checked terrain lies 0.3 m or
  more above it (fully from 1 m). The checked terrain is the cloth's ground points plus those of the
  adaptive filter that agree with them: an adaptive ground point is kept when it lies at most 0.5 m +
  0.8 × its distance above the cloth's ground nearby (on a grid of 1 m cells, up to 10 cells): terrain may
  rise that steeply, crowns rise faster. A top whose height on the checked terrain is below the minimum
  height is dropped (bare ground under a hanging cloth). On 144 unclassified generated plantations that
  no value was chosen on, the worst mean height error of a scene fell from 14.7 m to 0.73 m (median
  0.36 m to 0.18 m); the positions are the same, the mapping accuracy rose in 37 scenes and fell in
  none; the chain takes 1.2-1.6 times as long (more at higher densities). The log says on how much of the area the cloth lay
  more than 1 m below the checked terrain. Off: the cloth's terrain alone, as in the paper.</dd><dt>Model (optional)</dt><dd>A trained
  multi-scale classifier (.json, from <i>Train a multi-scale point classifier</i>). Empty: no classification;
  every vegetation above the minimum height can become a tree.</dd><dt>Palm classes and ground classes
  of the classifier (PALM_CLASSES, GROUND_CLASSES; advanced, default "5" and "2")</dt><dd>Which class
  codes of the model's labels are palms (they alone build the canopy surface) and ground (the terrain);
  comma lists. Set them when the model was trained on other codes, for example PALM_CLASSES=3 for a model
  trained on "1,2,3" with the palms in class 3. Without a model, GROUND_CLASSES says which existing classes
  of the cloud are ground.</dd><dt>Gaussian smoothing window (m,
  default 0 = automatic)</dt><dd>The canopy height model is smoothed with a Gaussian whose window of this many
  metres spans ±3 sigma: <b>sigma = window / 6</b>, the same at every resolution. <b>0 (default):
  automatic</b>, sigma = SMOOTHING_SCALE (0.12) times the crown spacing, e.g. 0.9 m for palms 8 m
  apart, or the scale SMOOTHING_CHOICES picks (below); the window used is reported (SMOOTHING_USED, m). A number fixes it (5 m, sigma 0.83 m, is
  the paper's palm setting of 20 px at 0.25 m); a window of one cell or less = no smoothing.
  Smoothing removes the small maxima of fronds; too much merges neighbouring palms.</dd><dt>Minimum
  tree height (m, default 3.5)</dt><dd>Lower maxima are no trees, and crowns stop at this height, except the low crowns of LOW_TOP_DEPTH (below).</dd><dt>Maximum
  crown radius (m, default 7; 0 = automatic)</dt><dd>Longest ray; bounds a crown. 0: the crown spacing,
  at least 3 m.</dd><dt>Number of rays (default
  32)</dt><dd>Vertices of each crown polygon (one ray every 11.25°).</dd><dt>Top window radius (m,
  default 1.75, advanced)</dt><dd>A fixed top window, used only when TOP_WINDOW is 0: a top must be the
  highest smoothed cell within this radius. 0 = off.</dd><dt>Minimum prominence
  of a top (m, default 0.03, advanced)</dt><dd>A top must rise this much above the saddle to any higher
  neighbouring crown (0.03 m: rounding noise only; the shape rule below merges the arches of a crown).</dd><dt>Merge
  distance / prominence (MERGE_DISTANCE, MERGE_PROMINENCE; m, default 0 = off / 2, advanced)</dt><dd>Tops
  closer than the distance to a higher top are one crown unless the saddle between them is deeper than
  the prominence (the former palm rule, 4 m; replaced by the shape rule).</dd><dt>Top depth (TOP_DEPTH;
  m, default 0.75, advanced)</dt><dd>The tree position is the centroid of the crown cells within this
  height below the top on the smoothed surface that connect to the highest one (the centre of a palm's
  ring of fronds rather than one frond; two tops in one crown do not put the tree between them); 0 =
  the highest cell.</dd><dt>Ray-based
  crown correction (default on) and its thresholds (SADDLE_RISE, RADIUS_TOLERANCE, MIN_BORDER_ANGLE;
  advanced)</dt><dd>From each top <i>N</i> rays run outwards until they leave the tree's segment,
  reach the maximum radius, or cross a saddle (the smoothed height rises again by more than <b>0.5
  m</b>: a leak into the next crown is cut there). A border point is then reset to the median radius
  of its four neighbouring rays when it deviates by more than <b>35 %</b> (0.35) of the tree's median
  radius both from its neighbours and from that median, or when the angle at it between its neighbouring
  border points is sharper than <b>60°</b>. The corrected border points form the crown polygon.</dd><dt>Crown
  scale (SMOOTHING_SCALE, DEFAULT_SPACING; advanced, default 0.12 and 9 m)</dt><dd>The crown spacing
  <i>s</i> is estimated from the canopy height model: the spacing sqrt(canopy area / number of maxima)
  of the maxima of the model smoothed with a sigma of 0.18 <i>s</i> (a fixed point), checked against the
  number of blobs (MARKER_SCALE) and at least 0.9 times the median distance between neighbouring maxima
  (where ground shows between the crowns), and how it grows with the palm height, <i>s(h)</i>. Where the
  canopy shows a planting grid (peaks of its autocorrelation), <i>s</i> is raised to the square root of
  the grid's area per palm when that is larger, so young palms and crowns split into several maxima
  do not shrink it; the log reports the grid. Where no grid is found near <i>s</i> (the separate
  fronds of young palms give a first spacing of 2-3 m on a 9 m grid), the grid is searched again
  from 2 and 4 times <i>s</i>, and used when its shortest step is more than 2.5 <i>s</i> and the crown
  blobs at its scale number about one per grid position. The automatic
  smoothing sigma is SMOOTHING_SCALE times <i>s</i>. With fewer than 12 maxima (a few palms) DEFAULT_SPACING
  (m, a usual planting spacing) is assumed.</dd><dt>Smoothing choices (SMOOTHING_CHOICES; advanced,
  default 0.09, 0.1, 0.11, 0.12)</dt><dd>With the automatic smoothing (a window of 0), the palms are
  found at SMOOTHING_SCALE and at each of these sigmas (fractions of the crown spacing <i>s</i>), and
  another scale replaces SMOOTHING_SCALE when its palms cover the canopy with at least 20 % fewer
  flaws: canopy farther than 0.7 <i>s</i> from every palm (a palm missed there) and palms closer than
  0.5 <i>s</i> to another (a crown split in two, counted half). No reference trees are needed. Crowns
  much wider than their spacing want less smoothing than mixed stands, and no one scale suits every
  plantation: on 240 fresh validation scenes the choice raised 10 and lowered none. The log reports
  the scale chosen. Empty: SMOOTHING_SCALE alone. Each scale finds its palms' tops once more (the
  crowns are drawn only for the scale kept): 2.0-2.5 times the detection's time, about a tenth of the
  inventory's (9-16 %) on an unclassified cloud (docs/benchmarks.md).</dd><dt>Top window as a fraction of the crown spacing
  (TOP_WINDOW; advanced, default 0.25)</dt><dd>A top must be the highest smoothed cell within TOP_WINDOW
  times <i>s(h)</i> at its height. 0: use the fixed radius.</dd><dt>Shape merging (SHAPE_MERGE,
  MAX_ELONGATION, SHAPE_MERGE_PROMINENCE; advanced, default 1.4, 1.5 and 2 m)</dt><dd>A top less than
  SHAPE_MERGE_PROMINENCE (m) above the saddle to a higher neighbour joins it when their union still
  looks like one crown: at most SHAPE_MERGE times <i>s(h)</i>² in area and at most MAX_ELONGATION (the
  square root of the ratio of its second moments) elongated. The arches of one palm are sectors of a
  round crown; two neighbours are an elongated pair. 0 = off.</dd><dt>Fragments (FRAGMENT_AREA,
  FRAGMENT_DISTANCE; advanced, default 0.35 and 0.6)</dt><dd>A crown smaller than FRAGMENT_AREA times
  <i>s</i>² whose top lies within FRAGMENT_DISTANCE times <i>s</i> of a higher, larger crown's top joins it
  (the fronds of a low palm that rise above the minimum height around a centre below it). 0 = off.</dd><dt>Blob
  markers (MARKER_SCALE; advanced, default 0.28)</dt><dd>The maxima of the scale-normalised Laplacian of
  Gaussian of the canopy height model at sigma = MARKER_SCALE times <i>s</i> (about the crown radius over
  the square root of 2) mark crowns: such a blob holds a whole crown, arches round a central pit or a
  narrow spear on top included. No merge of two groups that each hold a marker is made (by the top
  window, the prominence or the shape; only MIN_TOP_DISTANCE below overrides it), so touching crowns stay apart and a young palm on the skirt
  of a taller neighbour keeps its top; where crowns interlock, the smoothed maxima vanish faster than
  the crowns and the spacing is taken from the number of blobs when that is 13-30 % smaller. 0 = off.</dd><dt>Closest
  tops of two trees (MIN_TOP_DISTANCE; advanced, default 0.35)</dt><dd>Two tops closer than MIN_TOP_DISTANCE
  times <i>s(h)</i> at the lower one's height are one palm, the lower joining the higher, even when each
  holds a blob marker: a wide crown can give two blobs 2-3 m apart, while on the tuning plantations
  no two neighbouring palms stood closer than 0.42 <i>s(h)</i>. 0 = off.</dd><dt>Markers
  without a top (ORPHAN_DISTANCE, ORPHAN_DROP; advanced, default 0.6 and 1 m)</dt><dd>A blob marker farther than
  ORPHAN_DISTANCE times <i>s</i> from every top, where the smoothed canopy height model lies more than
  ORPHAN_DROP (m) below the top of the crown segment holding it, becomes a palm of its own, and that
  segment is shared between its tops by distance: a palm between taller neighbours whose smoothed
  surface rises all the way to a neighbour's top has no top of its own. Such a palm is placed at its
  marker, which lies downhill of its top (0.5-0.6 m in the median, 1-1.3 m at the 90th percentile),
  and its crown is cut short on the side of the taller neighbour. On the validation plantations it
  cut the omissions from 78 to 59 and added one commission. 0 = off.</dd><dt>Low crowns
  (LOW_TOP_DEPTH; advanced, default 0.5 m)</dt><dd>The smoothing lowers the peak of a small crown, so a
  young palm whose top reaches the minimum height can have no smoothed cell above it and be missed. A
  second pour from MIN_HEIGHT minus LOW_TOP_DEPTH adds each of its tops that lies outside every crown
  already found, with its part of the second segment, when the unsmoothed canopy height there reaches
  MIN_HEIGHT. The crowns already found stay as they are. 0 = off.</dd><dt>Gap tops (GAP_DISTANCE;
  advanced, default 0.7)</dt><dd>After the palms are found (and the smoothing chosen), every connected
  area of canopy above the minimum height that lies farther than GAP_DISTANCE times <i>s</i> from every
  palm, and is at least 0.02 <i>s</i>² large, gets a palm at its highest cell (on the canopy height
  model smoothed with a sigma of 0.03 <i>s</i>) when nothing within 0.2 <i>s</i> is higher and it lies
  0.5 <i>s</i> inside the raster: a short palm beside palms several metres taller, whose top the
  smoothing and the blob markers lose. It is placed at the centre of the cells within 0.35 <i>s</i> and
  1.5 m below its top (no higher), and shares the crown segment holding it by distance. At 0.7 these
  are the gaps that SMOOTHING_CHOICES counts. It needs a crown spacing estimated from 12 maxima or
  more. On the 1075 tuning scenes it raised 59 and lowered 3 (by at most 0.012), on 192 fresh ones it
  raised 15 and lowered none;
  the log says how many palms it added. 0 = off.</dd></dl><h3>Outputs</h3><p><b>Palms</b>
  (points) with tree_id, height (highest canopy height within the crown, m), crown_area (m²), crown_diameter
  (m) and rays_corrected; optionally the <b>crowns</b> (polygons) and the <b>canopy height model</b>.
  <i>GROUND_SOURCE</i> says where the ground came from (classes, csf or model); <i>TREE_COUNT</i>
  is the number of palms; <i>SMOOTHING_USED</i> the Gaussian smoothing window used (m).</p><h3>Accuracy</h3><p>On 240 generated plantations
  that no default was chosen on (16 kinds: crown shapes, touching and separated crowns, tilt, slopes,
  undergrowth, gaps, holes, blocks; 30-1000 points/m²) the mapping accuracy against every tree is 1.0 in
  the median scene and 0.97 in the worst (a plantation with broadleaf trees); every scene reaches 0.95.
  Earlier sets of such scenes went down to 0.79-0.82 where crowns of 9-11 m interlock at 1.33 times
  their spacing. Median position error 0.15 m, median height error 0.14 m. The palm values are
  not for forests: use grove:pouringtrees there. See docs/accuracy.md.</p><p>Reference: Kattenborn,
  T., Sperlich, M., Bataua, K. & Koch, B. (2014), Automatic single palm tree detection in plantations
  using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144.</p>
pouringtrees: >-
  <p>Finds single trees on a canopy height model (CHM) with the <b>pouring</b> algorithm of TreesVis
  and delineates their crowns with a <b>ray-based border correction</b>, as used by Kattenborn et
  al. (2014) for palms:</p><ol><li>the CHM is smoothed with a Gaussian (a fixed window, or one scaled
  to the <b>crown spacing</b> estimated from the CHM itself);</li><li>every local maximum
  at or above the minimum height is a tree top (a plateau is one top); maxima that are not the highest
  within the top window, or that rise less than the minimum prominence above the saddle to a higher
  neighbour, join that neighbour (optionally also when their union is one round crown), but never
  when both hold a <b>blob marker</b>;</li><li>each cell belongs to the top its steepest-ascent path reaches,
  the same as pouring water downhill from the tops until the surrounding minima: segments stop at
  minima, saddles and below the minimum height;</li><li>rays from each top to its segment border are
  corrected where their length or the angle between consecutive border points is implausible, and
  cut where they leak over a saddle into the next crown; the corrected border is the crown polygon.</li></ol><p>The
  defaults are generic (conifers and broadleaf trees): fixed windows, and blob markers scaled to the
  crown spacing estimated from the CHM. For palm plantations use <i>Palm
  inventory from a UAV point cloud</i>, or set the palm values given below (the graphical model
  <i>Palm inventory (model)</i> does).</p><h3>Parameters</h3><dl><dt>Canopy
  height model</dt><dd>A raster of heights above ground in metres (for example from <i>Canopy height
  model</i>) in a projected CRS. Nodata cells are ignored.</dd><dt>Band (advanced, default 1)</dt><dd>The
  band holding the heights.</dd><dt>Gaussian smoothing window (m, default 2.75; 0 = automatic)</dt><dd>The canopy
  height model is smoothed with a Gaussian whose window of this many metres spans ±3 sigma: <b>sigma
  = window / 6</b> (2.75 m: sigma 0.46 m, 11 px at 0.25 m), the same smoothing at every resolution.
  Smoothing removes the small maxima of branches and fronds; too much merges neighbouring trees.
  2.75 m suits conifers and broadleaf trees with crowns of 2-8 m, on CHMs of 0.25-1 m cells (on the
  real plots at 1 m cells MA 0.26 / 0.69 on NEON / MixedConifer, where a window of 11 pixels, as
  this parameter was until 0.1.0, gave 0.11 / 0.24). <b>0 = automatic</b>: sigma = SMOOTHING_SCALE
  times the crown spacing estimated from the CHM; a window of one cell or less = no smoothing. The
  window used is reported (SMOOTHING_USED, m).</dd><dt>Minimum tree height (m,
  default 3.5)</dt><dd>Lower maxima are no trees, and crowns stop at this height.</dd><dt>Maximum
  crown radius (m, default 7; 0 = automatic)</dt><dd>Longest ray; bounds a crown. 0: the crown spacing,
  at least 3 m.</dd><dt>Number of rays (default
  32)</dt><dd>Vertices of each crown polygon (one ray every 11.25°).</dd><dt>Top window radius (m,
  default 1.75, advanced)</dt><dd>A top must be the highest smoothed cell within this radius (as a
  local-maximum filter); a lower maximum is poured into its neighbour. 0 = off. Not used when TOP_WINDOW
  is set.</dd><dt>Minimum prominence
  of a top (m, default 0.5, advanced)</dt><dd>A top must rise this much above the saddle to any higher
  neighbouring crown; lower bumps (and flat, equal-height plateaus) join the higher crown, so a flat
  top is one tree.</dd><dt>Merge distance / prominence (MERGE_DISTANCE, MERGE_PROMINENCE; m, default
  0 = off / 2, advanced)</dt><dd>Tops closer than the distance to a higher top are one crown unless
  the saddle between them is deeper than the prominence.</dd><dt>Top depth (TOP_DEPTH; m, default 0.5, advanced)</dt><dd>The
  tree position is the centroid of the crown cells within this height below the smoothed top that
  connect to the highest one (the centre of a palm's ring of fronds rather than one frond; two tops in
  one crown do not put the tree between them); 0 = the highest cell.</dd><dt>Ray-based
  crown correction (default on) and its thresholds (SADDLE_RISE, RADIUS_TOLERANCE, MIN_BORDER_ANGLE;
  advanced)</dt><dd>From each top <i>N</i> rays run outwards until they leave the tree's segment,
  reach the maximum radius, or cross a saddle (the smoothed height rises again by more than <b>0.5
  m</b>: a leak into the next crown is cut there). A border point is then reset to the median radius
  of its four neighbouring rays when it deviates by more than <b>35 %</b> (0.35) of the tree's median
  radius both from its neighbours and from that median, or when the angle at it between its neighbouring
  border points is sharper than <b>60°</b>. The corrected border points form the crown polygon.</dd><dt>Crown
  scale (SMOOTHING_SCALE, DEFAULT_SPACING; advanced, default 0.08 and 6 m)</dt><dd>Used by the blob
  markers (on by default) and whatever is automatic (a smoothing window of 0, TOP_WINDOW, SHAPE_MERGE,
  FRAGMENT_AREA, GAP_DISTANCE or a maximum crown radius of 0). The crown spacing <i>s</i> is estimated from the CHM: the spacing
  sqrt(canopy area / number of maxima) of the maxima of the CHM smoothed with a sigma of 0.18 <i>s</i>
  (a fixed point), at least 0.9 times the median distance between neighbouring maxima (or the square
  root of the area per tree of a planting grid, where the canopy shows one, also a grid far above the
  first spacing that the crown blobs confirm, as for young palms; see <i>Palm inventory</i>), and how it
  grows with the tree height, <i>s(h)</i>. The automatic smoothing sigma is
  SMOOTHING_SCALE times <i>s</i> (0.08 by default; the palm inventory uses 0.12). A CHM with fewer than
  12 maxima says nothing about the spacing: DEFAULT_SPACING (m) is assumed.</dd><dt>Smoothing choices
  (SMOOTHING_CHOICES; advanced, default empty)</dt><dd>With the automatic smoothing (a window of 0):
  further sigmas (fractions of the crown spacing, a comma list such as 0.09, 0.1, 0.11) at which the
  trees are also found; one replaces SMOOTHING_SCALE when its trees cover the canopy with at least
  20 % fewer gaps and split crowns (see <i>Palm inventory</i>, whose default this is). Empty: no
  choice. It was chosen on plantations; forests were not tuned for it.</dd><dt>Top window as a
  fraction of the crown spacing (TOP_WINDOW; advanced, default 0 = use the radius)</dt><dd>A top must be
  the highest smoothed cell within TOP_WINDOW times <i>s(h)</i> at its height (as lidR's
  lmf(ws = f(h))); palms 0.25.</dd><dt>Shape merging (SHAPE_MERGE, MAX_ELONGATION,
  SHAPE_MERGE_PROMINENCE; advanced, default 0 = off, 1.5 and 2 m)</dt><dd>A top less than
  SHAPE_MERGE_PROMINENCE (m) above the saddle to a higher neighbour joins it when their union still
  looks like one crown: at most SHAPE_MERGE times <i>s(h)</i>² in area and at most MAX_ELONGATION (the
  square root of the ratio of its second moments) elongated. The arches of one palm are sectors of a
  round crown; two neighbours are an elongated pair. Palms 1.4; it merges small conifers into their
  neighbours, so it is off by default.</dd><dt>Fragments (FRAGMENT_AREA, FRAGMENT_DISTANCE; advanced,
  default 0 = off and 0.5)</dt><dd>A crown smaller than FRAGMENT_AREA times <i>s</i>² whose top lies
  within FRAGMENT_DISTANCE times <i>s</i> of a higher, larger crown's top joins it (the fronds of a low
  palm that rise above the minimum height around a centre below it). Palms 0.35 and 0.6.</dd><dt>Blob
  markers (MARKER_SCALE; advanced, default 0.18; 0 = off)</dt><dd>The maxima of the scale-normalised
  Laplacian of Gaussian of the CHM at sigma = MARKER_SCALE times <i>s</i> mark crowns: at about the
  crown radius over the square root of 2 such a blob holds a whole crown, arches round a central pit
  or a narrow spear on top included. No merge of two groups that each hold a marker is made (by the
  top window, the prominence or the shape; only MIN_TOP_DISTANCE overrides it), and where crowns interlock (the smoothed maxima then vanish faster than the crowns) the
  spacing is taken from the number of blobs when that is 13-30 % smaller. Palms 0.28. With the
  markers without a top (below) they find tall, narrow conifers that the top window merges with a
  neighbour: on the UAS clips of docs/accuracy.md the recall rose from 0.80 to 0.94 (lidR's lmf(ws =
  3): 0.88), MixedConifer from 0.675 to 0.683 and the generated forests' median stand from 0.64 to
  0.91; NEON fell from 0.278 to 0.272 (more detections of trees its boxes leave out). 0 = no markers
  (the defaults' results before them).</dd><dt>Closest tops of two trees
  (MIN_TOP_DISTANCE; advanced, default 0 = off)</dt><dd>Two tops closer than MIN_TOP_DISTANCE times
  <i>s(h)</i> at the lower one's height are one tree, even when each holds a blob marker. Palms
  0.35.</dd><dt>Markers without a top
  (ORPHAN_DISTANCE, ORPHAN_DROP; advanced, default 0.6 and 1 m; 0 = off)</dt><dd>With blob markers: a marker
  farther than ORPHAN_DISTANCE times <i>s</i> from every top, where the smoothed CHM lies more than
  ORPHAN_DROP (m) below the top of the segment holding it, becomes a tree of its own (a lower crown on
  a taller neighbour's flank), placed at the marker. The same for palms.</dd><dt>Low crowns
  (LOW_TOP_DEPTH; advanced, default 0 = off)</dt><dd>A second pour from MIN_HEIGHT minus LOW_TOP_DEPTH
  adds each of its tops outside every crown already found, when the unsmoothed CHM there reaches
  MIN_HEIGHT: small crowns whose smoothed peak the smoothing pushed below the minimum height. Palms
  0.5 m.</dd><dt>Gap tops (GAP_DISTANCE; advanced, default 0 = off)</dt><dd>Every connected area of
  canopy farther than GAP_DISTANCE times <i>s</i> from every tree found (and at least 0.02 <i>s</i>²)
  gets a tree at its highest cell when that is a top of its own (see <i>Palm inventory</i>, whose
  default, 0.7, this is). It was chosen on plantations; forests were not tuned for it.</dd></dl><h3>Outputs</h3><p><b>Tree
  tops</b> (points at the tree positions) with <i>tree_id</i>, <i>height</i> (the highest cell of
  the unsmoothed CHM within the crown, m), <i>crown_area</i> (m², of the crown polygon), <i>crown_diameter</i>
  (m, of the circle of the same area) and <i>rays_corrected</i>; optionally the <b>crowns</b> (polygons
  with the same tree_id) and the <b>crown segments</b> (raster of crown ids, the pouring segment within
  the corrected crown); the number of trees (TREE_COUNT) and the Gaussian smoothing window used
  (SMOOTHING_USED, m; the automatic one when SMOOTHING_SIZE is 0). No top above the minimum height
  gives empty outputs and a warning.</p><h3>Accuracy</h3><p>With the defaults, mapping accuracy
  (matched within 2 m / (trees + detections - matched)): NEON TEAK (9 plots, 295 crown boxes) 0.275,
  lidR's MixedConifer (205 trees) 0.683, UAS PNW clips (108 analyst tops) recall 0.935; the best
  lidR-style local-maximum filter tried reached 0.302, 0.691 and 0.880. On 30 generated forest stands
  of six kinds (docs/accuracy.md) the worst and the median stand reach 0.55 and 0.91 (lidR's lmf(ws
  = 3): 0.52 and 0.72).</p><h3>Caveats</h3><p>Suppressed trees under taller crowns cannot be seen
  from above. Too little smoothing splits crowns with several maxima (palm fronds, broadleaf crowns);
  too much merges small trees next to tall ones.</p><p>References: Weinacker, H., Koch, B. & Weinacker,
  R. (2004), TreesVis: a software system for simultaneous 3D-real-time visualisation of DTM, DSM,
  laser raw data, multispectral data, simple tree and building models, ISPRS Archives XXXVI-8/W2;
  Koch, B., Heyder, U. & Weinacker, H. (2006), Detection of individual tree crowns in airborne lidar
  data, PE&amp;RS 72(4), 357-363; Kattenborn, T. et al. (2014), ISPRS Archives XL-3, 139-144;
  Lindeberg, T. (1998), Feature detection with automatic scale selection, IJCV 30(2), 79-116.</p>
thresholdevaluation: >-
  <p>Judges a single-band raster, such as the occupancy map of <i>UAV orchard map</i>, a canopy height
  model or any other raster, against polygons you drew over clearly driveable and clearly obstructed
  areas (for example on an orthoimage). It picks a threshold, or tests yours, and reports precision,
  recall, F1, accuracy and the ROC AUC, with pictures that show how well the two classes separate.
  As in "Deriving precise orchard maps for unmanned ground vehicles from UAV images": <i>using a threshold
  of 0.4013 the two classes are almost linearly separable, with precision and recall both over 0.97</i>.</p><h3>Rules</h3><ul><li><b>Cells.</b>
  A cell counts for a polygon when its centre lies inside it (holes are holes; as GDAL's <i>Rasterize</i>
  without 'all touched').</li><li><b>Classes.</b> Obstacle is the positive class. A cell is predicted
  obstacle when its value &ge; the threshold.</li><li><b>Excluded cells.</b> Cells covered by polygons
  of both classes are excluded and counted. So are nodata cells, and cells outside the raster.</li><li><b>CRS.</b>
  Labels in another CRS are reprojected on the fly to the raster's CRS.</li><li><b>Repeat calls.</b>
  Metrics are exact counts; the same call twice gives the same numbers.</li></ul><h3>Parameters</h3><dl><dt>Input
  raster</dt><dd>Any single-band raster file GDAL reads, north-up. Higher values must mean 'more obstacle'
  (occupancy, height).</dd><dt>Band (default 1)</dt><dd>The band to evaluate.</dd><dt>Labelled areas</dt><dd>A
  polygon layer in any CRS. Label clear areas only and leave the edges of objects out: the method
  labels about 87 % of the field.</dd><dt>Label field</dt><dd>The field holding each polygon's class.
  Features whose label is NULL are ignored (and counted in the report).</dd><dt>Obstacle values (default
  "obstacle,1")</dt><dd>Comma list of the field values that mean obstacle; every other value is driveable.
  Case does not matter, and 1, 1.0 and '1' are the same.</dd><dt>Threshold (optional)</dt><dd>Test
  this threshold, in raster units. Leave it empty to have one chosen by the criterion. A threshold
  outside the values of the labelled cells is allowed, with a warning.</dd><dt>Criterion (default
  maximum F1)</dt><dd>How the threshold is chosen: <i>maximum F1</i> (balance of precision and recall);
  <i>Youden's J</i> (maximum recall &minus; false-positive rate: balances the two error rates whatever
  the class sizes); <i>precision = recall</i> (the break-even point). Ties go to the lowest threshold,
  the safer side.</dd></dl><h3>Outputs</h3><ul><li><b>Report</b> (HTML): one self-contained file,
  pictures embedded, that opens from an e-mail: the numbers, the confusion matrix, precision&ndash;recall
  and ROC curves with the threshold marked, histograms of the values per class with the threshold
  line, the thresholds of all three criteria, and the excluded cells and why.</li><li><b>Sweep table</b>
  (optional CSV): threshold, TP, FP, TN, FN, precision, recall, F1, accuracy and Youden's J for every
  threshold of the sweep.</li><li><b>Obstacle map</b> (optional): 1 obstacle, 0 driveable, nodata
  (255) where the input is nodata, on the input's grid; styled black / white, nodata amber.</li><li>Numbers:
  THRESHOLD, PRECISION, RECALL, F1, ACCURACY, ROC_AUC, N_OBSTACLE_CELLS, N_FREE_CELLS, N_EXCLUDED_CELLS.</li></ul><h3>The
  sweep</h3><p>Every distinct value of the labelled cells is tried as a threshold when there are at
  most 100,000 of them; otherwise a fine grid of 100,000 evenly spaced thresholds (the report says
  which). It is vectorised: 100 million labelled cells take seconds.</p><p>Caveats: precision is undefined
  when no cell is predicted obstacle. The numbers describe the labelled areas only, which are the
  clear cases; edges of objects, left out of the labels, are harder.</p><p>References: van Rijsbergen
  (1979), Information Retrieval (F1, break-even); Youden (1950), Cancer 3, 32&ndash;35; Fawcett (2006),
  An introduction to ROC analysis, Pattern Recognition Letters 27, 861&ndash;874.</p>
trainmultiscale: >-
  <p>Learns to tell classes of points apart (for example palms, other vegetation and ground) by how
  one-, two- or three-dimensional the cloud looks around each point at several scales: the multi-scale
  dimensionality criterion of CANUPO (Brodu &amp; Lague 2012), used by the palm paper to keep shrubs
  and broadleaf trees from being counted as palms. The result is a model file for <i>Classify points
  by multi-scale dimensionality</i> (grove:classifymultiscale) and <i>Palm inventory</i>.</p><h3>Parameters</h3><dl><dt>Training
  point cloud</dt><dd>A .las/.laz cloud whose classification field holds the training labels. It may
  be labelled only in part: points of classes not listed below (for example 0 or 1) still form the
  neighbourhoods but are not learned from, so you can label a few palms, a patch of other vegetation
  and some ground in a whole flight. Noise (7, 18) and withheld points are ignored.</dd><dt>Further
  training clouds (optional)</dt><dd>More labelled clouds, for example hand-segmented palms saved
  one file each. Their samples are pooled with the first cloud's.</dd><dt>Training polygons (optional)</dt><dd>Instead
  of labelling points, draw polygons over the orthomosaic or the canopy height model (a polygon layer
  with an integer class field): every point inside a polygon, seen from above, gets the polygon's
  class; points outside are context only, and the clouds' own classification is ignored. Draw palm
  crowns, patches of shrubs or broadleaf crowns and open ground. The layer is reprojected to the CRS
  of the first training cloud.</dd><dt>Class field of the polygons (default 'class')</dt><dd>The polygons'
  integer field with the class code.</dd><dt>Classes to learn (default '2,4,5')</dt><dd>Comma-separated
  class codes, optionally with names: '2=ground,4=other vegetation,5=palm'. Grove uses 2 ground, 3
  low vegetation / shrubs, 4 other (broadleaf) vegetation, 5 palm. At least two classes, each with
  at least 20 labelled points.</dd><dt>Scales (m, default '0.25,0.5,0.75,1,1.5,2,3,4,5,6')</dt><dd>Diameters
  of the balls around each point, as a list or min:step:max ranges ('0.1:0.1:1,1.5:0.5:6'). Cover
  the size of what separates the classes: from a few point spacings up to a crown diameter. The paper
  used 43 scales from 0.1 to 6 m; ten scales classify as well (measured) and are four times faster.</dd><dt>Maximum
  training points per class (default 10000)</dt><dd>Random training samples per class, over all clouds
  together. More is slower and rarely better.</dd><dt>Classifier (default: random forest)</dt><dd><i>Linear
  discriminant</i> is CANUPO's linear classifier (needs no extra package); <i>linear SVM</i> is a
  linear support vector machine; <i>random forest</i> (scikit-learn needed for training only) separates
  non-linear class boundaries and was clearly the most accurate on generated plantations (balanced
  accuracy 0.92 against 0.80-0.83 for the linear ones, four classes, before the smoothing of the classification).</dd><dt>Features
  per scale (advanced, default: proportions and spread)</dt><dd>Per scale, from the eigenvalues l1
  &gt;= l2 &gt;= l3 of the neighbours' covariance: <i>proportions and spread</i> p_i = l_i / (l1+l2+l3)
  and sqrt(l1+l2+l3) / r (how far the points spread in the ball of radius r); <i>proportions</i> p1,
  p2, p3 only; or CANUPO's barycentric coordinates a = p1-p2, b = 2(p2-p3). Measured on generated
  plantations, the spread adds 1-2 points of accuracy to every classifier, and the random forest does
  much better with proportions than with a, b (it can split on p3, the scatter, directly).</dd><dt>Model
  file</dt><dd>A .json file (with, for a random forest, a .npz of tree arrays of the same name beside
  it: keep them together). It is plain data, never pickle, so models can be shared safely.</dd><dt>Training
  report (optional)</dt><dd>An HTML page with the cross-validated balanced accuracy, the confusion
  matrix and a plot of how well each scale alone separates the classes.</dd></dl><h3>Outputs</h3><p>The
  model file, the optional report and <b>CV_BALANCED_ACCURACY</b> (5-fold cross-validated balanced
  accuracy, 0-1) and <b>N_SAMPLES</b>.</p><p>Reference: Brodu, N. &amp; Lague, D. (2012), 3D terrestrial
  lidar data classification of complex natural scenes using a multi-scale dimensionality criterion,
  ISPRS J. Photogramm. Remote Sens. 68, 121-134.</p>
voxelfilter: >-
  <p>Thins a point cloud to at most one point per cubic voxel. Each occupied voxel keeps exactly one
  <i>real</i> point: the one nearest to the centroid of the voxel's points (never a synthetic average,
  so every attribute of a kept point is its original value). It evens out the density of photogrammetric
  clouds, which are much denser on textured surfaces, and makes later steps faster. The palm paper
  filters with a 0.1 m minimum distance before classifying.</p><h3>Parameters</h3><dl><dt>Input point
  cloud</dt><dd>A .las or .laz file of any size: it is streamed in chunks of a million points, so
  memory stays bounded (about 1 GiB for the chunks plus about 180 bytes per occupied voxel, within
  a 2 GiB budget; clouds with more voxels are processed in strips).</dd><dt>Voxel size (m, default
  0.1)</dt><dd>Edge of the cubic voxels, in the units of the CRS. Voxels are aligned to multiples
  of it in CRS coordinates, so tiles and flights of the same site are thinned on the same grid. Use
  0.05-0.1 m before a multi-scale classification, 0.2-0.5 m for quick overviews. It must be positive.</dd></dl><h3>Outputs</h3><p>The
  subsampled point cloud: the kept points in their original order, with every dimension (classification,
  colour, GPS time, extra bytes...), the header's point format, scales and offsets, VLRs and the CRS
  unchanged. <b>KEPT_COUNT</b> is the number of points written (the number of occupied voxels).</p><h3>Details</h3><p>When
  two points are equally near the centroid (for example the two points of a two-point voxel), the
  one that comes first in the file is kept, so the result is deterministic. A coordinate lying exactly
  on a voxel boundary belongs to the voxel above it.</p><p>Reference: Kattenborn, T., Sperlich, M.,
  Bataua, K. & Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based
  photogrammetric point clouds, ISPRS Archives XL-3, 139-144 (a 0.1 m minimum-distance filter before
  the classification).</p>
samplescene: >-
  <p>Generates a synthetic UAV point cloud of an orchard (rows of bushes) or a palm plantation,
  with its truth, so that Grove's workflows can be tried inside QGIS without data of your own. The
  cloud imitates a photogrammetric one: uneven density, holes, noise, a few outliers, colours, and
  the sides of the plants seen obliquely. It is in EPSG:32632 (UTM 32N, metres).</p><h3>Parameters</h3><dl><dt>Kind
  of scene (default Orchard)</dt><dd>Orchard: hedgerow rows of bushes 1-1.5 m high on grass, for the
  orchard map and its evaluation. Plantation: oil palms (4-18 m) with some broadleaf trees and
  shrubs, for the palm inventory and its accuracy.</dd><dt>Size (m, a square; default 40)</dt><dd>Edge of
  the square scene, 5-2000 m.</dd><dt>Density (points/m², default 300)</dt><dd>Mean number of points per
  square metre; UAV photogrammetry gives 100-3000. A scene may have at most 20 million points
  (size² x density): choose a smaller size or density for more.</dd><dt>Random seed (default 1)</dt><dd>The
  same seed gives the same scene.</dd><dt>Classify the points with their true classes (advanced, default
  off)</dt><dd>Off: every point is unclassified (0), as straight out of photogrammetry. On: ground 2,
  grass and low vegetation 3, tall grass and broadleaf trees 4, bushes and palms 5, outliers 7 and
  18. The true class is always kept in the extra dimension TruthClass.</dd><dt>Unlabelled edge around
  every bush (m, advanced, default 0.15)</dt><dd>The labelled areas leave this much out on both sides
  of every bush outline, as a careful labeller would.</dd></dl><h3>Outputs</h3><dl><dt>Sample point
  cloud</dt><dd>LAZ (or LAS) file.</dd><dt>Reference trees (optional)</dt><dd>One point per palm or
  broadleaf tree (plantation) or per bush (orchard) with tree_id, height (m), crown_diameter (m; the
  bush's width for an orchard) and species: the reference of grove:detectionaccuracy.</dd><dt>Labelled
  obstacle and driveable areas (orchard, optional)</dt><dd>Polygons with the text field class:
  obstacle (the true bush footprints, shrunk by the edge) and free (the rest of the field, less the
  footprints grown by the edge): the labels of grove:thresholdevaluation (Label field class,
  Obstacle values obstacle). Plantations have none.</dd></dl><p><b>POINT_COUNT</b> and
  <b>TREE_COUNT</b> give the numbers of points and of trees or bushes.</p><p>References: the
  orchards imitate the scenes of Deriving precise orchard maps for unmanned ground vehicles from
  UAV images (the orchard-map recipe); the plantations those of Kattenborn, T., Sperlich, M.,
  Bataua, K. &amp; Koch, B. (2014), Automatic single palm tree detection in plantations using
  UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144.</p>
csfgroundtiles: >-
  <p>Classifies the ground of a whole estate (many LAS/LAZ files, 10<sup>9</sup> points and more)
  with the Cloth Simulation Filter of <i>Classify ground (cloth simulation)</i>, tile by tile, in
  parallel on Dask, as lidR's LAScatalog does: a regular grid of tiles, each read with a buffer from
  every file it overlaps (streaming, no file is loaded whole), the single-cloud algorithm run on the
  buffered tile, and only the tile's own points kept, so the classified tiles join without seams.</p><h3>Parameters</h3><dl><dt>Point
  clouds (INPUT)</dt><dd>A folder of .las/.laz files or several files, in one projected CRS (files
  in different CRSs are refused: Grove reprojects nothing). Only the headers are read before the work
  starts, so a damaged header is refused by name; COPC files are read with spatial queries.</dd><dt>Scene
  (default Relief), Cloth resolution (m, default 2.0), Classification threshold (m, default 0.5), Maximum
  iterations (default 500), Time step (advanced, default 0.65), Slope smoothing (default off)</dt><dd>As
  in grove:csfground.</dd><dt>Tile size (TILE_SIZE; m, default 0 = automatic)</dt><dd>Side of each
  tile, snapped to a multiple of the cloth resolution, so that the tiles' DTMs lie on one grid. 0
  chooses the largest tile whose buffered points need about 2 GiB of memory at the inputs' density.
  A tile size whose estimate exceeds the memory of a Dask worker is refused before any work.</dd><dt>Buffer
  around each tile (BUFFER; m, default 30)</dt><dd>Points this far around a tile are read with it
  but not kept. The cloth simulation is not local: the cloth at a tile's edge lacks its neighbours,
  and the edge effect fades over a few tens of metres (at least 10 cloth cells; on generated plantations
  the labels of a 20 m buffer agreed with one run over the whole area on 99.94 % of the points, 99.96
  % at 40 m). Built-up areas need more: on real lidar of a suburb, 94.6 % at 30 m and 99.6 % at 60 m,
  because over buildings and their data gaps the edge effect reaches further; use 60 m or more
  there. A buffer below 10 cloth cells (at least 20 m) is warned about.</dd><dt>Workers (WORKERS,
  default 0 = one per core)</dt><dd>Worker processes of the local Dask cluster, one thread each. Each
  needs the memory of one tile; use fewer workers than cores when memory is short.</dd><dt>Dask scheduler
  address (SCHEDULER, optional, default empty)</dt><dd>The address of a running Dask cluster, for
  example tcp://scheduler.example.org:8786: the tiles then run on its workers, which need Grove's
  core and must see the input and output folders at the same paths (see docs/guide_large_areas.md).
  Empty: the cores of this computer.</dd></dl><h3>Outputs</h3><ul><li><b>Output folder</b> (OUTPUT_FOLDER):
  one classified .laz per tile, named by its south-west corner (x_y.laz), holding the tile's own points
  with every dimension, ground class 2, off-ground class 1 and HeightAboveGround, as grove:csfground
  writes them. The folder is resumable: run again with the same inputs and parameters and only the
  missing tiles are redone. A folder holding another run's tiles is refused.</li><li><b>Cloth surface
  mosaic (DTM)</b> (optional): the cloth at the centres of cells of the cloth resolution, snapped
  to multiples of it; a .vrt names a GDAL virtual mosaic of the per-tile GeoTIFFs (dtm/ in the output
  folder), any other name one tiled, compressed GeoTIFF.</li><li>TILES (number of tiles), POINTS (number
  of points), GROUND_COUNT and OFFGROUND_COUNT.</li></ul><p>A tile that fails is tried once more;
  if it fails again, the algorithm names it and its reason, keeps the other tiles, and a rerun redoes
  only the missing ones. Cancel stops the workers; finished tiles are kept for a rerun.</p><p>Reference:
  Zhang, W. et al. (2016), An easy-to-use airborne LiDAR data filtering method based on cloth simulation,
  Remote Sensing 8(6), 501; tiles with buffers after Roussel, J.-R. et al. (2020), lidR: An R package
  for analysis of Airborne Laser Scanning (ALS) data, Remote Sensing of Environment 251, 112061.</p>
orchardmaptiles: >-
  <p>The orchard map of <i>UAV orchard map (two-pass CSF &rarr; occupancy)</i> over a whole estate,
  tile by tile with buffers, in parallel on Dask. Each tile runs the single-cloud chain on its buffered
  points and counts n and k in its own cells; the data-driven prior is then taken over the counts
  of all tiles (it counts observed cells, cells with off-ground and cells with ground points, which
  add up over the tiles), so the mosaic is the map one run over the whole area gives where the buffer
  suffices.</p><h3>Parameters</h3><dl><dt>Point clouds (INPUT)</dt><dd>A folder of .las/.laz files
  or several files in one projected CRS; see grove:csfgroundtiles.</dd><dt>Ground under the height band
  (GROUND_METHOD; default 1, adaptive), Coarse scene (default Relief), Coarse cloth resolution (m, default 2.0), Tolerance below the coarse cloth (m, default 0.2), Maximum
  height above ground (m, default 6.0), Fine cloth resolution (m, default 0.5), Fine classification
  threshold (m, default 0.2), Cell size (m, default 0.05)</dt><dd>As in grove:orchardmap.</dd><dt>Prior
  (default: data-driven), Alpha, Beta (advanced, manual prior, default 1)</dt><dd>As in grove:orchardmap;
  the data-driven prior is that of the whole area.</dd><dt>Grove refinement (advanced, default on), Remove
  the site's mean tilt (DETREND; advanced, default on), Fine cloth over the heights above the band's
  ground (FLATTEN; advanced, default on), Neighbourhood prior strength (NEIGHBOURHOOD;
  points, advanced, default 3), Obstacle sides (SIDE_STEP; m, advanced, default 0.1), Low vegetation:
  minimum obstacle height (MIN_OBSTACLE_HEIGHT; m, advanced, default 0.55)</dt><dd>As in grove:orchardmap. The tilt is that of each tile with its
  buffer; the neighbourhood of a cell on a tile's edge includes the neighbouring tile's cells.</dd><dt>Tile size (TILE_SIZE; m, default 0 = automatic)</dt><dd>Snapped to a
  multiple of the cell size and of both cloth resolutions, so that the tiles' maps lie on one grid.
  0 chooses the largest tile whose buffered points and cells need about 2 GiB of memory; a tile size
  whose estimate exceeds a worker's memory is refused before any work.</dd><dt>Buffer around each tile
  (BUFFER; m, default 30)</dt><dd>Points this far around a tile are read with it but not counted:
  both cloth simulations' edge effects (at least 10 coarse cloth cells, 20 m) and the 10 m neighbourhood
  of the low-outlier test.</dd><dt>Workers (WORKERS, default 0 = one per core), Dask scheduler address
  (SCHEDULER, optional, default empty)</dt><dd>As in grove:csfgroundtiles.</dd><dt>ROS maps per tile
  (ROS_MAPS, default off)</dt><dd>Also writes one ROS map_server map (YAML + PGM) per tile into ros/
  in the output folder (one map of a whole estate at 5 cm would not fit a PGM).</dd><dt>ROS free / occupied
  thresholds (FREE_THRESH, OCCUPIED_THRESH; advanced, defaults 0.196 / 0.65)</dt><dd>As in grove:occupancygrid.</dd></dl><h3>Outputs</h3><ul><li><b>Occupancy
  map</b>: the mosaic of the posterior mean occupancy (a .vrt of the per-tile GeoTIFFs in occupancy/,
  or one tiled, compressed GeoTIFF), nodata where no point fell.</li><li><b>Counts</b> (optional):
  n, k and the posterior standard deviation, the same way.</li><li><b>Output folder</b> (OUTPUT_FOLDER):
  the per-tile maps and the counts of each tile; resumable as in grove:csfgroundtiles.</li><li>Numbers:
  TILES (number of tiles), POINTS (number of points), KEPT_COUNT, REMOVED_COUNT (height filter), GROUND_COUNT
  (fine pass), ALPHA_USED, BETA_USED (the prior used), CELLS (observed cells).</li></ul><p>References:
  Deriving precise orchard maps for unmanned ground vehicles from UAV images (the method); Zhang,
  W. et al. (2016), An easy-to-use airborne LiDAR data filtering method based on cloth simulation,
  Remote Sensing 8(6), 501; Roussel, J.-R. et al. (2020), lidR: An R package for analysis of Airborne
  Laser Scanning (ALS) data, Remote Sensing of Environment 251, 112061 (tiles with buffers).</p>
palminventorytiles: >-
  <p>The palm inventory of <i>Palm inventory from a UAV point cloud</i> over a whole estate, tile
  by tile with buffers, in parallel on Dask. A palm belongs to the tile whose core holds its top, and
  that tile keeps its whole crown (the buffer holds the rest of it), so every palm is counted once,
  with ids unique across the estate (numbered tile by tile, north to south, west to east).</p><h3>Parameters</h3><dl><dt>Point
  clouds (INPUT)</dt><dd>A folder of .las/.laz files or several files in one projected CRS; see grove:csfgroundtiles.
  Classify the ground of all files the same way (or of none): a tile uses the class-2 points when
  it has them and a cloth simulation otherwise.</dd><dt>Resolution (m, default 0.25), Gaussian smoothing
  window (m, default 0 = automatic), Minimum tree height (m, default 3.5), Voxel size (m, default 0.1; 0
  = off)</dt><dd>As in grove:palminventory. With automatic values the crown scale (the crown spacing and
  how it grows with the palm height) is estimated once, on the tile with the most points, before the
  other tiles' palms (the other workers compute those tiles' canopy height models meanwhile), and
  every tile uses it: the smoothing and the windows are then the same on both sides
  of every seam. The log gives the spacing. An estate whose blocks differ much in age is better run
  block by block.</dd><dt>Ground (GROUND_METHOD, default 0 = cloth simulation), Check the cloth's
  terrain for the heights (TERRAIN_CHECK; advanced, default on)</dt><dd>As in grove:palminventory, for
  the tiles without ground points.</dd><dt>Model (trained point classifier, optional)</dt><dd>As
  in grove:palminventory; every worker reads it.</dd><dt>Palm classes and ground classes of the classifier
  (PALM_CLASSES, GROUND_CLASSES; advanced, default "5" and "2")</dt><dd>As in grove:palminventory.</dd><dt>Maximum
  crown radius (m, default 7), Number of rays (default 32), Top window radius (TOP_RADIUS; m, default 1.75),
  Minimum prominence of a top (MIN_PROMINENCE; m, default 0.03), Merge distance / prominence (MERGE_DISTANCE,
  MERGE_PROMINENCE; m, default 0 = off / 2), Top depth (TOP_DEPTH; m, default 0.75), Ray-based crown
  correction (default on) and its thresholds (SADDLE_RISE default 0.5 m, RADIUS_TOLERANCE default 0.35,
  MIN_BORDER_ANGLE default 60 degrees), the crown scale (SMOOTHING_SCALE default 0.12, DEFAULT_SPACING
  default 9 m, TOP_WINDOW default 0.25), smoothing choices (SMOOTHING_CHOICES default 0.09, 0.1, 0.11,
  0.12; the estate's fullest tile chooses, for every tile), shape merging (SHAPE_MERGE default 1.4, MAX_ELONGATION default
  1.5, SHAPE_MERGE_PROMINENCE default 2 m), fragments (FRAGMENT_AREA default 0.35, FRAGMENT_DISTANCE
  default 0.6), blob markers (MARKER_SCALE default 0.28), the closest tops of two trees
  (MIN_TOP_DISTANCE default 0.35), markers without a top (ORPHAN_DISTANCE default 0.6,
  ORPHAN_DROP default 1 m), low crowns (LOW_TOP_DEPTH default 0.5 m) and gap tops (GAP_DISTANCE
  default 0.7; advanced)</dt><dd>As in
  grove:palminventory; the log counts the gap tops of the tiles' cores.</dd><dt>Tile size (TILE_SIZE; m, default
  0 = automatic)</dt><dd>Snapped to a multiple of the resolution and the voxel size, so that the tiles'
  canopy height models lie on one grid. 0 chooses the largest tile whose buffered points and cells
  need about 2 GiB of memory; a tile size whose estimate exceeds a worker's memory is refused before
  any work.</dd><dt>Buffer around each tile (BUFFER; m, default 30)</dt><dd>Points this far around a
  tile are read with it but not kept: the largest crown reaching out of the tile (twice the maximum
  crown radius, 14 m), half the smoothing window (2.5 m for a 5 m window) and the top window, and
  the cloth simulation's edge effects when the ground is not classified (20 m or more). A buffer below
  what the parameters need is warned about.</dd><dt>Workers (WORKERS, default 0 = one per core), Dask
  scheduler address (SCHEDULER, optional, default empty)</dt><dd>As in grove:csfgroundtiles.</dd></dl><h3>Outputs</h3><ul><li><b>Palms</b>
  (points, one layer for the whole estate, e.g. a GeoPackage) with tree_id, height, crown_area, crown_diameter
  and rays_corrected, as grove:palminventory; optionally the <b>crowns</b> (polygons, each whole).</li><li><b>Canopy
  height mosaic</b> (optional): a .vrt of the per-tile GeoTIFFs in chm/, or one tiled, compressed GeoTIFF.</li><li><b>Output
  folder</b> (OUTPUT_FOLDER): the trees and CHM of each tile; resumable as in grove:csfgroundtiles.</li><li>TILES
  (number of tiles), POINTS (number of points) and TREE_COUNT (number of palms).</li></ul><p>Reference:
  Kattenborn, T., Sperlich, M., Bataua, K. & Koch, B. (2014), Automatic single palm tree detection
  in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144; tiles
  with buffers after Roussel, J.-R. et al. (2020), lidR: An R package for analysis of Airborne Laser
  Scanning (ALS) data, Remote Sensing of Environment 251, 112061.</p>
