<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1">
<context>
    <name>CanopyHeightAlgorithm</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="4"/>
        <source>Canopy height model (DTM, DSM, nDSM)</source>
        <translation>Kronenhöhenmodell (DGM, DOM, nDOM)</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="41"/>
        <source>Input point cloud (classified)</source>
        <translation>Eingabe-Punktwolke (klassifiziert)</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="42"/>
        <source>Resolution (m)</source>
        <translation>Auflösung (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="45"/>
        <source>Ground classes</source>
        <translation>Bodenklassen</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="47"/>
        <source>Excluded classes</source>
        <translation>Ausgeschlossene Klassen</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="50"/>
        <source>DSM classes (empty: all non-excluded points)</source>
        <translation>DOM-Klassen (leer: alle nicht ausgeschlossenen Punkte)</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="53"/>
        <source>DTM method</source>
        <translation>DGM-Verfahren</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="53"/>
        <source>TIN (linear, Delaunay)</source>
        <translation>TIN (linear, Delaunay)</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="53"/>
        <source>IDW (k nearest)</source>
        <translation>IDW (k nächste Nachbarn)</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="60"/>
        <source>Canopy height model (nDSM)</source>
        <translation>Kronenhöhenmodell (nDOM)</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="155"/>
        <source>Terrain model (DTM)</source>
        <translation>Geländemodell (DGM)</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="155"/>
        <source>Surface model (DSM)</source>
        <translation>Oberflächenmodell (DOM)</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="68"/>
        <source>Ground points</source>
        <translation>Bodenpunkte</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="69"/>
        <source>Filled DSM cells</source>
        <translation>Gefüllte DOM-Zellen</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="70"/>
        <source>Highest canopy (m)</source>
        <translation>Höchste Krone (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="123"/>
        <source>Choose a file for the canopy height model.</source>
        <translation>Wählen Sie eine Datei für das Kronenhöhenmodell.</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="132"/>
        <source>Reading {0}</source>
        <translation>Lese {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="141"/>
        <source>{0} x {1} cells at {2:g} m; {3} ground points; {4} empty DSM cells filled.</source>
        <translation>{0} x {1} Zellen zu {2:g} m; {3} Bodenpunkte; {4} leere DOM-Zellen gefüllt.</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="155"/>
        <source>Canopy height</source>
        <translation>Kronenhöhe</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="110"/>
        <source>ground classes</source>
        <translation>Bodenklassen</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="110"/>
        <source>excluded classes</source>
        <translation>ausgeschlossene Klassen</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="110"/>
        <source>DSM classes</source>
        <translation>DOM-Klassen</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="98"/>
        <source>The terrain model is in {0}, the point cloud in {1}. Reproject the terrain model to the cloud&apos;s CRS first (Raster &gt; Projections &gt; Warp).</source>
        <translation>Das Geländemodell liegt in {0}, die Punktwolke in {1}. Projizieren Sie das Geländemodell zuerst in das KBS der Punktwolke um (Raster &gt; Projektionen &gt; Transformieren (Warp)).</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="57"/>
        <source>Terrain model to measure from instead of the ground points</source>
        <translation>Geländemodell, von dem statt von den Bodenpunkten gemessen wird</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="84"/>
        <source>The point cloud or the terrain model has no CRS; the terrain model is used as it is, in the cloud&apos;s coordinates.</source>
        <translation>Die Punktwolke oder das Geländemodell hat kein KBS; das Geländemodell wird so verwendet, wie es ist, in den Koordinaten der Punktwolke.</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="146"/>
        <source>The terrain model does not cover {0} of the cloud&apos;s cells ({1:.1%}); they are nodata.</source>
        <translation>Das Geländemodell deckt {0} Zellen der Punktwolke nicht ab ({1:.1%}); sie sind NoData.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="5"/>
        <source>&lt;p&gt;Builds three aligned rasters from a classified point cloud: the terrain (DTM), the surface (DSM) and the canopy height above the terrain (nDSM, &lt;i&gt;DSM - DTM&lt;/i&gt;), as in Kattenborn et al. (2014) for palm detection. The canopy height model is the input of &lt;i&gt;Detect trees by pouring&lt;/i&gt;.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Input point cloud&lt;/dt&gt;&lt;dd&gt;A classified .las/.laz file: ground must be in class 2 (or the classes of &lt;i&gt;Ground classes&lt;/i&gt;), unless a terrain model is given (below). A cloud without ground points is refused: classify it first with &lt;i&gt;Classify ground (cloth simulation)&lt;/i&gt;. The CRS must be projected.&lt;/dd&gt;&lt;dt&gt;Resolution (m, default 0.25)&lt;/dt&gt;&lt;dd&gt;Cell size of all three rasters. The grid is snapped to multiples of it, so rasters of neighbouring tiles and other flights align cell for cell. 0.25 m suits UAV photogrammetry (100+ points/m²); use 0.5-1 m for sparse airborne lidar.&lt;/dd&gt;&lt;dt&gt;Ground classes (default &quot;2&quot;)&lt;/dt&gt;&lt;dd&gt;Comma-separated classes that are ground.&lt;/dd&gt;&lt;dt&gt;Excluded classes (default &quot;7,18&quot;)&lt;/dt&gt;&lt;dd&gt;Classes ignored everywhere (low and high noise). Withheld points are ignored too.&lt;/dd&gt;&lt;dt&gt;DSM classes (optional)&lt;/dt&gt;&lt;dd&gt;Only these classes build the surface, for example &quot;5&quot; (palms after a classification) so that undergrowth and other vegetation do not appear in the canopy height. Empty: every non-excluded point.&lt;/dd&gt;&lt;dt&gt;DTM method (default TIN)&lt;/dt&gt;&lt;dd&gt;&lt;i&gt;TIN&lt;/i&gt;: linear interpolation on the Delaunay triangulation of the ground points (exact at the points, no overshoot). &lt;i&gt;IDW&lt;/i&gt;: inverse-distance weighting of the 8 nearest ground points (power 2), smoother on noisy ground. Before either, ground points are averaged per 0.5 m cell (or per cell when coarser).&lt;/dd&gt;&lt;dt&gt;Terrain model to measure from instead of the ground points (TERRAIN; optional raster)&lt;/dt&gt;&lt;dd&gt;A terrain raster you already have (a survey DTM, the national elevation model, the DTM of an earlier flight), in the cloud's CRS and height unit, north or south up: the canopy height is measured from it, interpolated bilinearly between its cell centres at each cell's centre (up to the raster's edge; a nodata cell is left out of the weighting), and the cloud needs no ground points (the DTM method and the ground classes are not used). Only the window over the cloud is read, with the band's scale and offset; cells it does not cover are nodata, and the log says how many. Band 1 is read; a raster in another CRS is refused (reproject it with &lt;i&gt;Warp&lt;/i&gt;); the same CRS written another way (an EPSG code and a WKT) is accepted.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Method&lt;/h3&gt;&lt;p&gt;&lt;b&gt;DSM&lt;/b&gt;: the highest point per cell. &lt;b&gt;Gaps&lt;/b&gt;: empty cells inside the data's footprint (sparse lidar between returns, photogrammetric holes over low-texture patches) are filled from their rim inwards by ring means (each empty cell takes the mean of its filled neighbours, repeatedly), which never overshoots the surrounding heights. The footprint is the area covered by points, closed over gaps up to 2 m and with enclosed holes filled; outside it all rasters are nodata. With DSM classes, cells holding only other points are bare (canopy height 0). &lt;b&gt;Edges&lt;/b&gt;: outside the convex hull of the ground points the TIN is extended by IDW of the nearest ground points, a weighted mean of real ground heights, so the DTM never takes wild values at the edges. &lt;b&gt;nDSM&lt;/b&gt;: DSM - DTM with negative values clamped to 0.&lt;/p&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;p&gt;Float32 GeoTIFFs (nodata -9999) in the cloud's CRS: the canopy height model (styled with a height ramp), optionally the terrain model (DTM) and the surface model (DSM), in absolute heights; the number of ground points used (GROUND_COUNT; 0 with a terrain model), of filled DSM cells (FILLED_CELLS) and the highest canopy (MAX_HEIGHT, m).&lt;/p&gt;&lt;p&gt;Reference: Kattenborn, T., Sperlich, M., Bataua, K. &amp; Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Erzeugt aus einer klassifizierten Punktwolke drei deckungsgleiche Raster: das Gelände (DGM), die Oberfläche (DOM) und die Kronenhöhe über dem Gelände (nDOM, &lt;i&gt;DOM - DGM&lt;/i&gt;), wie bei Kattenborn et al. (2014) für die Palmenerkennung. Das Kronenhöhenmodell ist die Eingabe von &lt;i&gt;Bäume per Pouring erkennen&lt;/i&gt;.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Eingabe-Punktwolke&lt;/dt&gt;&lt;dd&gt;Eine klassifizierte .las/.laz-Datei: Der Boden muss in Klasse 2 liegen (oder in den Klassen von &lt;i&gt;Bodenklassen&lt;/i&gt;), es sei denn, ein Geländemodell ist angegeben (unten). Eine Punktwolke ohne Bodenpunkte wird abgelehnt: Klassifizieren Sie sie zuerst mit &lt;i&gt;Boden klassifizieren (Tuchsimulation)&lt;/i&gt;. Das KBS muss projiziert sein.&lt;/dd&gt;&lt;dt&gt;Auflösung (m, Standard 0.25)&lt;/dt&gt;&lt;dd&gt;Zellengröße aller drei Raster. Das Raster wird auf Vielfache davon ausgerichtet, sodass Raster benachbarter Kacheln und anderer Befliegungen Zelle für Zelle übereinstimmen. 0.25 m eignet sich für UAV-Photogrammetrie (100+ Punkte/m²); verwenden Sie 0.5-1 m für dünnes luftgestütztes Lidar.&lt;/dd&gt;&lt;dt&gt;Bodenklassen (Standard &quot;2&quot;)&lt;/dt&gt;&lt;dd&gt;Kommagetrennte Klassen, die Boden sind.&lt;/dd&gt;&lt;dt&gt;Ausgeschlossene Klassen (Standard &quot;7,18&quot;)&lt;/dt&gt;&lt;dd&gt;Klassen, die überall ignoriert werden (niedriges und hohes Rauschen). Zurückgehaltene Punkte (withheld) werden ebenfalls ignoriert.&lt;/dd&gt;&lt;dt&gt;DOM-Klassen (optional)&lt;/dt&gt;&lt;dd&gt;Nur diese Klassen bilden die Oberfläche, zum Beispiel &quot;5&quot; (Palmen nach einer Klassifizierung), damit Unterwuchs und andere Vegetation nicht in der Kronenhöhe erscheinen. Leer: jeder nicht ausgeschlossene Punkt.&lt;/dd&gt;&lt;dt&gt;DGM-Verfahren (Standard TIN)&lt;/dt&gt;&lt;dd&gt;&lt;i&gt;TIN&lt;/i&gt;: lineare Interpolation auf der Delaunay-Triangulation der Bodenpunkte (exakt an den Punkten, kein Überschwingen). &lt;i&gt;IDW&lt;/i&gt;: inverse Distanzgewichtung der 8 nächsten Bodenpunkte (Potenz 2), glatter bei verrauschtem Boden. Vor beiden Verfahren werden die Bodenpunkte je Zelle von 0.5 m gemittelt (oder je Rasterzelle, wenn diese gröber ist).&lt;/dd&gt;&lt;dt&gt;Geländemodell, von dem statt von den Bodenpunkten gemessen wird (TERRAIN; optionales Raster)&lt;/dt&gt;&lt;dd&gt;Ein Geländeraster, das Sie bereits haben (ein vermessenes DGM, das amtliche Höhenmodell, das DGM einer früheren Befliegung), im KBS und in der Höheneinheit der Punktwolke, nord- oder südorientiert: Die Kronenhöhe wird von ihm aus gemessen, bilinear zwischen seinen Zellmittelpunkten am Mittelpunkt jeder Zelle interpoliert (bis an den Rand des Rasters; eine NoData-Zelle bleibt bei der Gewichtung außen vor), und die Punktwolke braucht keine Bodenpunkte (DGM-Verfahren und Bodenklassen werden dann nicht verwendet). Nur das Fenster über der Punktwolke wird gelesen, mit Skalierung und Versatz des Kanals; Zellen, die es nicht abdeckt, sind NoData, und das Protokoll nennt ihre Anzahl. Kanal 1 wird gelesen; ein Raster in einem anderen KBS wird abgelehnt (projizieren Sie es mit &lt;i&gt;Warp&lt;/i&gt; um); dasselbe KBS in anderer Schreibweise (ein EPSG-Code und ein WKT) wird angenommen.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Verfahren&lt;/h3&gt;&lt;p&gt;&lt;b&gt;DOM&lt;/b&gt;: der höchste Punkt je Zelle. &lt;b&gt;Lücken&lt;/b&gt;: Leere Zellen innerhalb der Datenabdeckung (dünnes Lidar zwischen den Echos, photogrammetrische Löcher über texturarmen Flächen) werden vom Rand nach innen durch Ringmittel gefüllt (jede leere Zelle erhält wiederholt den Mittelwert ihrer gefüllten Nachbarn), was nie über die umgebenden Höhen hinausschießt. Die Abdeckung ist die von Punkten bedeckte Fläche, über Lücken bis 2 m geschlossen und mit gefüllten eingeschlossenen Löchern; außerhalb davon sind alle Raster NoData. Mit DOM-Klassen sind Zellen, die nur andere Punkte enthalten, kahl (Kronenhöhe 0). &lt;b&gt;Ränder&lt;/b&gt;: Außerhalb der konvexen Hülle der Bodenpunkte wird das TIN durch IDW der nächsten Bodenpunkte erweitert, ein gewichtetes Mittel echter Bodenhöhen, sodass das DGM an den Rändern nie wilde Werte annimmt. &lt;b&gt;nDOM&lt;/b&gt;: DOM - DGM, wobei negative Werte auf 0 gesetzt werden.&lt;/p&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;p&gt;Float32-GeoTIFFs (NoData -9999) im KBS der Punktwolke: das Kronenhöhenmodell (mit einer Höhenfarbskala dargestellt), optional das Geländemodell (DGM) und das Oberflächenmodell (DOM) in absoluten Höhen; die Anzahl der verwendeten Bodenpunkte (GROUND_COUNT; 0 mit einem Geländemodell) und der gefüllten DOM-Zellen (FILLED_CELLS) sowie die höchste Krone (MAX_HEIGHT, m).&lt;/p&gt;&lt;p&gt;Literatur: Kattenborn, T., Sperlich, M., Bataua, K. &amp; Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/canopy_height.py" line="139"/>
        <source>Heights above the terrain model {0}.</source>
        <translation>Höhen über dem Geländemodell {0}.</translation>
    </message>
</context>
<context>
    <name>ClassifyGroundAlgorithm</name>
    <message>
        <location filename="../algorithms/classify_ground.py" line="32"/>
        <source>Input point cloud</source>
        <translation>Eingabe-Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_ground.py" line="33"/>
        <source>Grid cell (m)</source>
        <translation>Rasterzelle (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_ground.py" line="34"/>
        <source>Terrain slope tolerated by the opening (rise over run)</source>
        <translation>Vom Opening tolerierte Geländeneigung (Höhe je Strecke)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_ground.py" line="36"/>
        <source>Largest object radius (m)</source>
        <translation>Größter Objektradius (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_ground.py" line="37"/>
        <source>Ground threshold (m)</source>
        <translation>Bodenschwellenwert (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_ground.py" line="38"/>
        <source>Slope allowance (m)</source>
        <translation>Hangzuschlag (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_ground.py" line="39"/>
        <source>Classified point cloud</source>
        <translation>Klassifizierte Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_ground.py" line="54"/>
        <source>Terrain model (DTM)</source>
        <translation>Geländemodell (DGM)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_ground.py" line="42"/>
        <source>Ground points</source>
        <translation>Bodenpunkte</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_ground.py" line="43"/>
        <source>Off-ground points</source>
        <translation>Nicht-Bodenpunkte</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="8"/>
        <source>Classify ground (adaptive)</source>
        <translation>Boden klassifizieren (adaptiv)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="9"/>
        <source>&lt;p&gt;Separates ground from off-ground points with one parameter set for every scene: airborne lidar of towns, forests and steep slopes as well as dense UAV photogrammetry of orchards and plantations (no ground under the canopy). Points near the terrain surface are ground (class 2), all others off-ground (class 1); every point gets its signed height above the terrain in the float32 extra dimension &lt;b&gt;HeightAboveGround&lt;/b&gt; (in the unit of the cloud's z). Noise (7, 18) and withheld points are left out and keep their class. Unlike &lt;i&gt;Classify ground (cloth simulation)&lt;/i&gt; there is no scene to choose: every parameter is optional to touch.&lt;/p&gt;&lt;h3&gt;Method&lt;/h3&gt;&lt;p&gt;A slope-thresholded progressive morphological filter after SMRF (Pingel, Clarke &amp;amp; McBride 2013): the lowest points of a grid are opened with growing windows and cells whose height drops by more than the slope times the window are objects; the terrain under objects is interpolated (harmonic membrane), and a point is ground when it lies within the threshold of the surface, plus an allowance for the surface's slope. Grove's changes make one parameter set work from 0.2 to several thousand points per m²: robust cell lows (the 1 % quantile, so low blunders of photogrammetry do not pin the surface), two low-outlier tests, planes fitted near the edges so that terrain rising towards the edge is not cut, the cell lows moved to the cell centres along the slope, and a slope allowance capped at the local point spacing.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Input point cloud&lt;/dt&gt;&lt;dd&gt;A .las or .laz file (LAS 1.0-1.4, any point format) in a projected CRS.&lt;/dd&gt;&lt;dt&gt;Grid cell (CELL_SIZE; m, advanced, default 1.5)&lt;/dt&gt;&lt;dd&gt;Resolution of the terrain grid.&lt;/dd&gt;&lt;dt&gt;Terrain slope tolerated by the opening (SLOPE; rise over run, advanced, default 0.15)&lt;/dt&gt;&lt;dd&gt;Higher keeps more relief (terraces, embankments) and more low objects.&lt;/dd&gt;&lt;dt&gt;Largest object radius (WINDOW; m, advanced, default 24)&lt;/dt&gt;&lt;dd&gt;Half the width of the largest building or crown to remove.&lt;/dd&gt;&lt;dt&gt;Ground threshold (THRESHOLD; m, advanced, default 0.5)&lt;/dt&gt;&lt;dd&gt;Points within this height of the surface (plus the slope allowance) are ground.&lt;/dd&gt;&lt;dt&gt;Slope allowance (SLOPE_SCALE; m, advanced, default 1.25)&lt;/dt&gt;&lt;dd&gt;On sloped terrain the tolerance grows by the slope times the smaller of this and the local point spacing (a horizontal uncertainty).&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;p&gt;The classified point cloud (every point, in the same order, every other dimension, VLR and the CRS unchanged), optionally the &lt;b&gt;terrain model (DTM)&lt;/b&gt; as a GeoTIFF at the grid cell, and the numbers of ground (GROUND_COUNT) and off-ground (OFFGROUND_COUNT) points.&lt;/p&gt;&lt;h3&gt;Accuracy&lt;/h3&gt;&lt;p&gt;ISPRS filter-test samples 11-71 (8 of the 15), one parameter set: total error 3.99 % on average when each sample is classified with the parameters chosen on the other seven (leave-one-out; the official CSF's best single set: 13.6 %), 3.35 % with the defaults, which were chosen on all eight. Under the canopy of generated orchards and plantations (validation scenes) the terrain is 0.02-0.14 m from the truth, also on 20-45 % slopes, where a 2 m cloth hangs metres below. The edge planes are fitted to the cells next to each edge, so ground that rises or falls in waves up to the edge of a clipped plot is followed there (on a generated orchard with 10 m of rolling relief the terrain within 4 m of the edges lay 0.3-3.5 m too low while they were fitted 12-37 m in). See docs/accuracy.md.&lt;/p&gt;&lt;p&gt;Reference: Pingel, T. J., Clarke, K. C. &amp;amp; McBride, W. A. (2013), An improved simple morphological filter for the terrain classification of airborne LIDAR data, ISPRS Journal of Photogrammetry and Remote Sensing 77, 21-30.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Trennt Boden- von Nicht-Bodenpunkten mit einem einzigen Parametersatz für jede Szene: luftgestütztes Lidar von Städten, Wäldern und Steilhängen ebenso wie dichte UAV-Photogrammetrie von Obstanlagen und Plantagen (kein Boden unter dem Kronendach). Punkte nahe der Geländeoberfläche sind Boden (Klasse 2), alle anderen Nicht-Boden (Klasse 1); jeder Punkt erhält seine vorzeichenbehaftete Höhe über dem Gelände in der float32-Zusatzdimension &lt;b&gt;HeightAboveGround&lt;/b&gt; (in der Einheit der z-Werte der Punktwolke). Rauschen (7, 18) und zurückgehaltene Punkte werden ausgelassen und behalten ihre Klasse. Anders als bei &lt;i&gt;Boden klassifizieren (Tuchsimulation)&lt;/i&gt; gibt es keine Szene zu wählen: Alle Parameter können Sie auf ihren Standardwerten belassen.&lt;/p&gt;&lt;h3&gt;Verfahren&lt;/h3&gt;&lt;p&gt;Ein progressiver morphologischer Filter mit Neigungsschwellenwert nach SMRF (Pingel, Clarke &amp;amp; McBride 2013): Die niedrigsten Punkte eines Rasters werden mit wachsenden Fenstern geöffnet (Opening), und Zellen, deren Höhe um mehr als die Neigung mal die Fenstergröße abfällt, sind Objekte; das Gelände unter Objekten wird interpoliert (harmonische Membran), und ein Punkt ist Boden, wenn er innerhalb des Schwellenwerts von der Oberfläche liegt, zuzüglich eines Zuschlags für die Neigung der Oberfläche. Groves Änderungen sorgen dafür, dass ein einziger Parametersatz von 0.2 bis zu mehreren tausend Punkten je m² funktioniert: robuste Zellminima (das 1-%-Quantil, damit niedrige Fehlpunkte der Photogrammetrie die Oberfläche nicht festhalten), zwei Tests auf niedrige Ausreißer, nahe den Rändern angepasste Ebenen, damit zum Rand hin ansteigendes Gelände nicht abgeschnitten wird, entlang der Neigung in die Zellmitten verschobene Zellminima und ein auf den lokalen Punktabstand begrenzter Hangzuschlag.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Eingabe-Punktwolke&lt;/dt&gt;&lt;dd&gt;Eine .las- oder .laz-Datei (LAS 1.0-1.4, beliebiges Punktformat) in einem projizierten KBS.&lt;/dd&gt;&lt;dt&gt;Rasterzelle (CELL_SIZE; m, erweitert, Standard 1.5)&lt;/dt&gt;&lt;dd&gt;Auflösung des Geländerasters.&lt;/dd&gt;&lt;dt&gt;Vom Opening tolerierte Geländeneigung (SLOPE; Höhe je Strecke, erweitert, Standard 0.15)&lt;/dt&gt;&lt;dd&gt;Höhere Werte erhalten mehr Relief (Terrassen, Böschungen) und mehr niedrige Objekte.&lt;/dd&gt;&lt;dt&gt;Größter Objektradius (WINDOW; m, erweitert, Standard 24)&lt;/dt&gt;&lt;dd&gt;Die halbe Breite des größten zu entfernenden Gebäudes oder der größten zu entfernenden Krone.&lt;/dd&gt;&lt;dt&gt;Bodenschwellenwert (THRESHOLD; m, erweitert, Standard 0.5)&lt;/dt&gt;&lt;dd&gt;Punkte, die höchstens so weit von der Oberfläche entfernt liegen (zuzüglich des Hangzuschlags), sind Boden.&lt;/dd&gt;&lt;dt&gt;Hangzuschlag (SLOPE_SCALE; m, erweitert, Standard 1.25)&lt;/dt&gt;&lt;dd&gt;In geneigtem Gelände wächst die Toleranz um die Neigung mal den kleineren Wert aus diesem Parameter und dem lokalen Punktabstand (eine horizontale Unsicherheit).&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;p&gt;Die klassifizierte Punktwolke (jeder Punkt in derselben Reihenfolge, alle anderen Dimensionen, VLR und das KBS unverändert), optional das &lt;b&gt;Geländemodell (DGM)&lt;/b&gt; als GeoTIFF in der Größe der Rasterzelle sowie die Anzahl der Boden- (GROUND_COUNT) und Nicht-Bodenpunkte (OFFGROUND_COUNT).&lt;/p&gt;&lt;h3&gt;Genauigkeit&lt;/h3&gt;&lt;p&gt;ISPRS-Filtertest, Proben 11-71 (8 der 15), ein einziger Parametersatz: Gesamtfehler im Mittel 3.99 %, wenn jede Probe mit den auf den anderen sieben gewählten Parametern klassifiziert wird (Leave-one-out; der beste einzelne Parametersatz des offiziellen CSF: 13.6 %), 3.35 % mit den Standardwerten, die auf allen acht gewählt wurden. Unter dem Kronendach generierter Obstanlagen und Plantagen (Validierungsszenen) weicht das Gelände 0.02-0.14 m von der Wahrheit ab, auch an Hängen von 20-45 %, wo ein Tuch von 2 m Meter tief darunter hängt. Die Randebenen werden an die Zellen neben jedem Rand angepasst, sodass Boden, der bis an den Rand einer ausgeschnittenen Fläche in Wellen steigt oder fällt, dort verfolgt wird (in einer generierten Obstanlage mit 10 m welligem Relief lag das Gelände innerhalb von 4 m der Ränder 0.3-3.5 m zu tief, solange sie 12-37 m weiter innen angepasst wurden). Siehe docs/accuracy.md.&lt;/p&gt;&lt;p&gt;Literatur: Pingel, T. J., Clarke, K. C. &amp;amp; McBride, W. A. (2013), An improved simple morphological filter for the terrain classification of airborne LIDAR data, ISPRS Journal of Photogrammetry and Remote Sensing 77, 21-30.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>ClassifyMultiscaleAlgorithm</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="12"/>
        <source>Classify points by multi-scale dimensionality</source>
        <translation>Punkte nach Multiskalen-Dimensionalität klassifizieren</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="33"/>
        <source>Input point cloud</source>
        <translation>Eingabe-Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="34"/>
        <source>Model file (.json)</source>
        <translation>Modelldatei (.json)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="34"/>
        <source>Grove model (*.json)</source>
        <translation>Grove-Modell (*.json)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="37"/>
        <source>Classified point cloud</source>
        <translation>Klassifizierte Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="38"/>
        <source>Smoothing cell (m, 0 = off)</source>
        <translation>Glättungszelle (m, 0 = aus)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="41"/>
        <source>Class to clean of small clusters (-1: none)</source>
        <translation>Von kleinen Clustern zu bereinigende Klasse (-1: keine)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="44"/>
        <source>Minimum cluster extent (m)</source>
        <translation>Minimale Clusterausdehnung (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="47"/>
        <source>Connectivity distance (m, 0 = automatic)</source>
        <translation>Verbindungsabstand (m, 0 = automatisch)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="50"/>
        <source>Core point spacing (m, 0 = every point)</source>
        <translation>Kernpunktabstand (m, 0 = jeder Punkt)</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="53"/>
        <source>Points classified</source>
        <translation>Klassifizierte Punkte</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="54"/>
        <source>Points reassigned by cleaning</source>
        <translation>Durch Bereinigung neu zugeordnete Punkte</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="56"/>
        <source>Mean confidence</source>
        <translation>Mittlere Konfidenz</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="70"/>
        <source>The minimum cluster extent must be 0 (no cleaning) or more metres, got {0}.</source>
        <translation>Die minimale Clusterausdehnung muss 0 (keine Bereinigung) oder mehr Meter betragen, angegeben: {0}.</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="73"/>
        <source>The smoothing cell, the connectivity distance and the core point spacing must be 0 (off / automatic / every point) or positive.</source>
        <translation>Glättungszelle, Verbindungsabstand und Kernpunktabstand müssen 0 (aus / automatisch / jeder Punkt) oder positiv sein.</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="77"/>
        <source>Class {0} is not one of the model&apos;s classes ({1}); no small clusters are removed.</source>
        <translation>Klasse {0} gehört nicht zu den Klassen des Modells ({1}); es werden keine kleinen Cluster entfernt.</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="81"/>
        <source>Model: {0} on {1} scales, classes {2}</source>
        <translation>Modell: {0} auf {1} Skalen, Klassen {2}</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="93"/>
        <source>Class {0} ({1}): {2} points</source>
        <translation>Klasse {0} ({1}): {2} Punkte</translation>
    </message>
    <message>
        <location filename="../algorithms/classify_multiscale.py" line="95"/>
        <source>{0} points of small class-{1} clusters reassigned.</source>
        <translation>{0} Punkte kleiner Cluster der Klasse {1} neu zugeordnet.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="13"/>
        <source>&lt;p&gt;Classifies every point with a model made by &lt;i&gt;Train multi-scale point classifier&lt;/i&gt; (grove:trainmultiscale): the eigenvalues of the neighbourhood of each point at the model&apos;s scales say how linear, planar or volumetric the cloud is around it, and the model turns that into a class (CANUPO, Brodu &amp;amp; Lague 2012). Afterwards small clusters of one class, for example bits of &quot;ground&quot; in crowns, are handed to the next best class, as in the palm paper.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Input point cloud&lt;/dt&gt;&lt;dd&gt;A .las/.laz file. Noise (7, 18) and withheld points keep their class and take no part. Its density should be similar to the training clouds&apos; (voxel-filter both the same way, e.g. 0.1 m).&lt;/dd&gt;&lt;dt&gt;Model file&lt;/dt&gt;&lt;dd&gt;The .json model (a random-forest model also needs its .npz beside it). Models of another format version or feature definition, and edited or damaged files, are refused with an explanation.&lt;/dd&gt;&lt;dt&gt;Smoothing cell (m, default 1.0)&lt;/dt&gt;&lt;dd&gt;Point-wise class probabilities are noisy, while neighbouring points mostly belong to the same object: each point takes the mean probabilities of the points in its cell and the 26 cells around it (a box three cells wide). 1 m made palm and broadleaf crowns homogeneous and raised the balanced accuracy on generated plantations from 0.93 to 0.97; use 0.3-0.5 m for small objects, 0 to turn it off.&lt;/dd&gt;&lt;dt&gt;Class to clean of small clusters (default 2, ground)&lt;/dt&gt;&lt;dd&gt;Connected clusters of this class smaller than the minimum extent are reassigned to the class with the next highest score. Use -1 for no cleaning. A class the model does not know is skipped with a warning.&lt;/dd&gt;&lt;dt&gt;Minimum cluster extent (m, default 0.5)&lt;/dt&gt;&lt;dd&gt;A cluster whose largest bounding-box side is below this is reassigned. 0 turns cleaning off.&lt;/dd&gt;&lt;dt&gt;Connectivity distance (m, advanced, default 0 = automatic)&lt;/dt&gt;&lt;dd&gt;Points of the class are put into cubes of this side; cubes sharing a face, edge or corner are connected. So points closer than the distance are always in one cluster. Automatic: the larger of half the minimum extent and three times the median spacing of the class&apos;s points.&lt;/dd&gt;&lt;dt&gt;Core point spacing (m, advanced, default 0 = every point)&lt;/dt&gt;&lt;dd&gt;With a spacing, features are computed only at a voxel-grid subsample of the cloud (one point per voxel of this size) and every point takes the class and confidence of its nearest core point. 0.1 m on a dense UAV cloud is several times faster at little cost in accuracy.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;p&gt;The classified point cloud: every point in the same order with every other attribute unchanged, the classification set to the model&apos;s class codes and a float32 extra dimension &lt;b&gt;Confidence&lt;/b&gt;: the margin between the best and second-best class probability (0 on the boundary, 1 certain; 0 for noise and withheld points). &lt;b&gt;CLASSIFIED_COUNT&lt;/b&gt;, &lt;b&gt;REASSIGNED_COUNT&lt;/b&gt; (points moved by the cleaning) and &lt;b&gt;MEAN_CONFIDENCE&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;Reference: Brodu, N. &amp;amp; Lague, D. (2012), ISPRS J. Photogramm. Remote Sens. 68, 121-134; Kattenborn, T. et al. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Klassifiziert jeden Punkt mit einem Modell aus &lt;i&gt;Multiskalen-Punktklassifikator trainieren&lt;/i&gt; (grove:trainmultiscale): Die Eigenwerte der Nachbarschaft jedes Punktes auf den Skalen des Modells zeigen, wie linear, planar oder volumetrisch die Punktwolke um ihn herum ist, und das Modell macht daraus eine Klasse (CANUPO, Brodu &amp;amp; Lague 2012). Anschließend werden kleine Cluster einer Klasse, zum Beispiel Reste von &quot;Boden&quot; in Kronen, der nächstbesten Klasse zugewiesen, wie in der Palmen-Studie.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Eingabe-Punktwolke&lt;/dt&gt;&lt;dd&gt;Eine .las/.laz-Datei. Rauschen (7, 18) und zurückgehaltene Punkte behalten ihre Klasse und werden nicht berücksichtigt. Ihre Dichte sollte der der Trainings-Punktwolken ähneln (dünnen Sie beide gleich mit dem Voxelfilter aus, z. B. 0.1 m).&lt;/dd&gt;&lt;dt&gt;Modelldatei&lt;/dt&gt;&lt;dd&gt;Das .json-Modell (ein Random-Forest-Modell benötigt außerdem seine .npz-Datei daneben). Modelle einer anderen Formatversion oder Merkmalsdefinition sowie bearbeitete oder beschädigte Dateien werden mit einer Erklärung abgelehnt.&lt;/dd&gt;&lt;dt&gt;Glättungszelle (m, Standard 1.0)&lt;/dt&gt;&lt;dd&gt;Punktweise Klassenwahrscheinlichkeiten sind verrauscht, während benachbarte Punkte meist zum selben Objekt gehören: Jeder Punkt erhält die mittleren Wahrscheinlichkeiten der Punkte in seiner Zelle und den 26 Zellen um sie herum (ein Würfel von drei Zellen Kantenlänge). 1 m machte Palmen- und Laubbaumkronen homogen und erhöhte die balancierte Gesamtgenauigkeit auf generierten Plantagen von 0.93 auf 0.97; verwenden Sie 0.3-0.5 m für kleine Objekte, 0 zum Ausschalten.&lt;/dd&gt;&lt;dt&gt;Von kleinen Clustern zu bereinigende Klasse (Standard 2, Boden)&lt;/dt&gt;&lt;dd&gt;Zusammenhängende Cluster dieser Klasse, die kleiner als die minimale Ausdehnung sind, werden der Klasse mit der nächsthöheren Bewertung zugewiesen. Verwenden Sie -1 für keine Bereinigung. Eine Klasse, die das Modell nicht kennt, wird mit einer Warnung übersprungen.&lt;/dd&gt;&lt;dt&gt;Minimale Clusterausdehnung (m, Standard 0.5)&lt;/dt&gt;&lt;dd&gt;Ein Cluster, dessen längste Seite des umgebenden Quaders unter diesem Wert liegt, wird neu zugewiesen. 0 schaltet die Bereinigung aus.&lt;/dd&gt;&lt;dt&gt;Verbindungsabstand (m, erweitert, Standard 0 = automatisch)&lt;/dt&gt;&lt;dd&gt;Die Punkte der Klasse werden in Würfel dieser Kantenlänge eingeteilt; Würfel mit gemeinsamer Fläche, Kante oder Ecke sind verbunden. Punkte, die näher als dieser Abstand beieinanderliegen, sind also immer in einem Cluster. Automatisch: der größere Wert aus der halben minimalen Ausdehnung und dem Dreifachen des Medians der Punktabstände der Klasse.&lt;/dd&gt;&lt;dt&gt;Kernpunktabstand (m, erweitert, Standard 0 = jeder Punkt)&lt;/dt&gt;&lt;dd&gt;Mit einem Abstand werden die Merkmale nur an einer Voxelraster-Ausdünnung der Punktwolke berechnet (ein Punkt je Voxel dieser Größe), und jeder Punkt übernimmt Klasse und Konfidenz seines nächsten Kernpunkts. 0.1 m ist bei einer dichten UAV-Punktwolke um ein Mehrfaches schneller, bei geringen Einbußen an Genauigkeit.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;p&gt;Die klassifizierte Punktwolke: jeder Punkt in derselben Reihenfolge mit allen anderen Attributen unverändert, die Klassifizierung auf die Klassencodes des Modells gesetzt und eine float32-Zusatzdimension &lt;b&gt;Confidence&lt;/b&gt;: die Differenz zwischen der Wahrscheinlichkeit der besten und der zweitbesten Klasse (0 an der Grenze, 1 sicher; 0 für Rauschen und zurückgehaltene Punkte). &lt;b&gt;CLASSIFIED_COUNT&lt;/b&gt;, &lt;b&gt;REASSIGNED_COUNT&lt;/b&gt; (durch die Bereinigung verschobene Punkte) und &lt;b&gt;MEAN_CONFIDENCE&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;Literatur: Brodu, N. &amp;amp; Lague, D. (2012), ISPRS J. Photogramm. Remote Sens. 68, 121-134; Kattenborn, T. et al. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>CsfGroundAlgorithm</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="16"/>
        <source>Classify ground (cloth simulation)</source>
        <translation>Boden klassifizieren (Tuchsimulation)</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground.py" line="34"/>
        <source>Input point cloud</source>
        <translation>Eingabe-Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground.py" line="35"/>
        <source>Scene</source>
        <translation>Szene</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground.py" line="36"/>
        <source>Cloth resolution (m)</source>
        <translation>Tuchauflösung (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground.py" line="37"/>
        <source>Classification threshold (m)</source>
        <translation>Klassifizierungsschwellenwert (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground.py" line="38"/>
        <source>Maximum iterations</source>
        <translation>Maximale Iterationen</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground.py" line="39"/>
        <source>Time step</source>
        <translation>Zeitschritt</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground.py" line="40"/>
        <source>Slope smoothing</source>
        <translation>Hangglättung</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground.py" line="42"/>
        <source>Classified point cloud</source>
        <translation>Klassifizierte Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground.py" line="59"/>
        <source>Cloth surface (DTM)</source>
        <translation>Tuchoberfläche (DGM)</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground.py" line="45"/>
        <source>Ground points</source>
        <translation>Bodenpunkte</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground.py" line="46"/>
        <source>Off-ground points</source>
        <translation>Nicht-Bodenpunkte</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="17"/>
        <source>&lt;p&gt;Separates ground from off-ground points with the Cloth Simulation Filter (CSF): the cloud is turned upside down and a simulated cloth is dropped onto it. Where the cloth comes to rest it follows the terrain; points close to the cloth are ground (class 2), all others off-ground (class 1). Every point also gets its signed height above the cloth in the float32 extra dimension &lt;b&gt;HeightAboveGround&lt;/b&gt; (m), which &lt;i&gt;Filter points by height above ground&lt;/i&gt; and the orchard map use.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Input point cloud&lt;/dt&gt;&lt;dd&gt;A .las or .laz file (LAS 1.0-1.4, any point format). Points classified as noise (7, 18) or flagged withheld are left out of the simulation and keep their class.&lt;/dd&gt;&lt;dt&gt;Scene&lt;/dt&gt;&lt;dd&gt;The cloth&apos;s rigidness. &lt;i&gt;Steep slope&lt;/i&gt; (soft cloth) follows steep terrain and terraces; &lt;i&gt;Relief&lt;/i&gt; (default) suits gently undulating orchards and plantations; &lt;i&gt;Flat&lt;/i&gt; (stiff cloth) suits flat fields and bridges the dense canopy of hedgerows best. Same as in CloudCompare.&lt;/dd&gt;&lt;dt&gt;Cloth resolution (m, default 2.0)&lt;/dt&gt;&lt;dd&gt;Spacing of the cloth&apos;s particles. It must be larger than the largest gap in the ground below off-ground objects: about the width of a bush row or a crown. Smaller values follow small terrain detail but let the cloth sag into bushes; 0.5 m suits a second, fine pass after removing tall objects.&lt;/dd&gt;&lt;dt&gt;Classification threshold (m, default 0.5)&lt;/dt&gt;&lt;dd&gt;Points within this distance of the cloth are ground. Use 0.1-0.3 m for dense, precise photogrammetric or lidar clouds of short vegetation, 0.5 m for noisy clouds.&lt;/dd&gt;&lt;dt&gt;Maximum iterations (default 500)&lt;/dt&gt;&lt;dd&gt;The simulation stops earlier once the cloth moves less than 5 mm.&lt;/dd&gt;&lt;dt&gt;Time step (advanced, default 0.65)&lt;/dt&gt;&lt;dd&gt;Gravity step of the simulation; rarely changed.&lt;/dd&gt;&lt;dt&gt;Slope smoothing (default off)&lt;/dt&gt;&lt;dd&gt;After the simulation, pulls large unsettled parts of the cloth onto the terrain where it is continuous (steep slopes, embankments). Turn it on for steep terrain.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;p&gt;The classified point cloud (every point, in the same order, with every other dimension, VLR and the CRS unchanged), optionally the cloth surface as a GeoTIFF DTM at the cloth resolution, and the numbers of ground and off-ground points. A LAS 1.4 .laz input (point formats 6-10) written as .laz is not compressed again: only the classification and HeightAboveGround are encoded, and every other field is copied from the input as it is, which makes writing several times faster (with numba installed).&lt;/p&gt;&lt;h3&gt;Photogrammetry and lidar&lt;/h3&gt;&lt;p&gt;UAV photogrammetric clouds have no ground under dense canopy: keep the cloth resolution larger than the widest canopy. Lidar clouds with ground returns under trees allow finer cloths.&lt;/p&gt;&lt;p&gt;Reference: Zhang, W. et al. (2016), An easy-to-use airborne LiDAR data filtering method based on cloth simulation, Remote Sensing 8(6), 501. Grove&apos;s implementation follows the official CSF library step by step, in its sequential order, and gives the library&apos;s labels; unlike the library on several threads it is deterministic.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Trennt Boden- von Nicht-Bodenpunkten mit dem Cloth Simulation Filter (CSF, Tuchsimulation): Die Punktwolke wird auf den Kopf gestellt, und ein simuliertes Tuch wird auf sie fallen gelassen. Wo das Tuch zur Ruhe kommt, folgt es dem Gelände; Punkte nahe am Tuch sind Boden (Klasse 2), alle anderen Nicht-Boden (Klasse 1). Jeder Punkt erhält außerdem seine vorzeichenbehaftete Höhe über dem Tuch in der float32-Zusatzdimension &lt;b&gt;HeightAboveGround&lt;/b&gt; (m), die &lt;i&gt;Punkte nach Höhe über Grund filtern&lt;/i&gt; und die Obstanlagenkarte verwenden.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Eingabe-Punktwolke&lt;/dt&gt;&lt;dd&gt;Eine .las- oder .laz-Datei (LAS 1.0-1.4, beliebiges Punktformat). Als Rauschen (7, 18) klassifizierte oder als zurückgehalten (withheld) markierte Punkte werden aus der Simulation ausgelassen und behalten ihre Klasse.&lt;/dd&gt;&lt;dt&gt;Szene&lt;/dt&gt;&lt;dd&gt;Die Steifigkeit des Tuchs. &lt;i&gt;Steilhang&lt;/i&gt; (weiches Tuch) folgt steilem Gelände und Terrassen; &lt;i&gt;Relief&lt;/i&gt; (Standard) eignet sich für sanft gewellte Obstanlagen und Plantagen; &lt;i&gt;Flach&lt;/i&gt; (steifes Tuch) eignet sich für ebene Felder und überbrückt das dichte Kronendach von Hecken am besten. Wie in CloudCompare.&lt;/dd&gt;&lt;dt&gt;Tuchauflösung (m, Standard 2.0)&lt;/dt&gt;&lt;dd&gt;Abstand der Partikel des Tuchs. Er muss größer sein als die größte Lücke im Boden unter Nicht-Boden-Objekten: etwa die Breite einer Buschreihe oder einer Krone. Kleinere Werte folgen kleinen Geländedetails, lassen das Tuch aber in Büsche durchhängen; 0.5 m eignet sich für einen zweiten, feinen Durchgang nach dem Entfernen hoher Objekte.&lt;/dd&gt;&lt;dt&gt;Klassifizierungsschwellenwert (m, Standard 0.5)&lt;/dt&gt;&lt;dd&gt;Punkte innerhalb dieses Abstands vom Tuch sind Boden. Verwenden Sie 0.1-0.3 m für dichte, präzise photogrammetrische oder Lidar-Punktwolken niedriger Vegetation, 0.5 m für verrauschte Punktwolken.&lt;/dd&gt;&lt;dt&gt;Maximale Iterationen (Standard 500)&lt;/dt&gt;&lt;dd&gt;Die Simulation endet früher, sobald sich das Tuch um weniger als 5 mm bewegt.&lt;/dd&gt;&lt;dt&gt;Zeitschritt (erweitert, Standard 0.65)&lt;/dt&gt;&lt;dd&gt;Schwerkraftschritt der Simulation; wird selten geändert.&lt;/dd&gt;&lt;dt&gt;Hangglättung (Standard aus)&lt;/dt&gt;&lt;dd&gt;Zieht nach der Simulation große, nicht zur Ruhe gekommene Teile des Tuchs auf das Gelände, wo dieses stetig ist (Steilhänge, Böschungen). Schalten Sie sie für steiles Gelände ein.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;p&gt;Die klassifizierte Punktwolke (jeder Punkt in derselben Reihenfolge, mit allen anderen Dimensionen, VLR und dem KBS unverändert), optional die Tuchoberfläche als GeoTIFF-DGM in der Tuchauflösung sowie die Anzahl der Boden- und Nicht-Bodenpunkte. Eine LAS-1.4-.laz-Eingabe (Punktformate 6-10), die als .laz geschrieben wird, wird nicht neu komprimiert: Nur die Klassifizierung und HeightAboveGround werden kodiert, alle anderen Felder werden unverändert aus der Eingabe übernommen. Das macht das Schreiben um ein Mehrfaches schneller (mit installiertem numba).&lt;/p&gt;&lt;h3&gt;Photogrammetrie und Lidar&lt;/h3&gt;&lt;p&gt;Photogrammetrische UAV-Punktwolken haben unter dichtem Kronendach keinen Boden: Halten Sie die Tuchauflösung größer als das breiteste Kronendach. Lidar-Punktwolken mit Bodenechos unter Bäumen erlauben feinere Tücher.&lt;/p&gt;&lt;p&gt;Literatur: Zhang, W. et al. (2016), An easy-to-use airborne LiDAR data filtering method based on cloth simulation, Remote Sensing 8(6), 501. Groves Implementierung folgt der offiziellen CSF-Bibliothek Schritt für Schritt, in deren sequenzieller Reihenfolge, und liefert dieselben Labels wie die Bibliothek; anders als die Bibliothek mit mehreren Threads ist sie deterministisch.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>CsfGroundTilesAlgorithm</name>
    <message>
        <location filename="../algorithms/csf_ground_tiles.py" line="47"/>
        <source>Scene</source>
        <translation>Szene</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground_tiles.py" line="48"/>
        <source>Cloth resolution (m)</source>
        <translation>Tuchauflösung (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground_tiles.py" line="49"/>
        <source>Classification threshold (m)</source>
        <translation>Klassifizierungsschwellenwert (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground_tiles.py" line="50"/>
        <source>Maximum iterations</source>
        <translation>Maximale Iterationen</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground_tiles.py" line="51"/>
        <source>Time step</source>
        <translation>Zeitschritt</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground_tiles.py" line="52"/>
        <source>Slope smoothing</source>
        <translation>Hangglättung</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground_tiles.py" line="55"/>
        <source>Cloth surface mosaic (DTM)</source>
        <translation>Mosaik der Tuchoberfläche (DGM)</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground_tiles.py" line="58"/>
        <source>Ground points</source>
        <translation>Bodenpunkte</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground_tiles.py" line="59"/>
        <source>Off-ground points</source>
        <translation>Nicht-Bodenpunkte</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground_tiles.py" line="76"/>
        <source>Cloth simulation in tiles</source>
        <translation>Tuchsimulation in Kacheln</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground_tiles.py" line="80"/>
        <source>{0} tiles, {1} points: {2} ground, {3} off-ground ({4} left out as noise or withheld).</source>
        <translation>{0} Kacheln, {1} Punkte: {2} Boden, {3} Nicht-Boden ({4} als Rauschen oder zurückgehalten ausgelassen).</translation>
    </message>
    <message>
        <location filename="../algorithms/csf_ground_tiles.py" line="89"/>
        <source>Cloth surface (DTM)</source>
        <translation>Tuchoberfläche (DGM)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="20"/>
        <source>Classify ground in tiles (large areas)</source>
        <translation>Boden in Kacheln klassifizieren (große Gebiete)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="21"/>
        <source>&lt;p&gt;Classifies the ground of a whole estate (many LAS/LAZ files, 10&lt;sup&gt;9&lt;/sup&gt; points and more) with the Cloth Simulation Filter of &lt;i&gt;Classify ground (cloth simulation)&lt;/i&gt;, tile by tile, in parallel on Dask, as lidR&apos;s LAScatalog does: a regular grid of tiles, each read with a buffer from every file it overlaps (streaming, no file is loaded whole), the single-cloud algorithm run on the buffered tile, and only the tile&apos;s own points kept, so the classified tiles join without seams.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Point clouds (INPUT)&lt;/dt&gt;&lt;dd&gt;A folder of .las/.laz files or several files, in one projected CRS (files in different CRSs are refused: Grove reprojects nothing). Only the headers are read before the work starts, so a damaged header is refused by name; COPC files are read with spatial queries.&lt;/dd&gt;&lt;dt&gt;Scene (default Relief), Cloth resolution (m, default 2.0), Classification threshold (m, default 0.5), Maximum iterations (default 500), Time step (advanced, default 0.65), Slope smoothing (default off)&lt;/dt&gt;&lt;dd&gt;As in grove:csfground.&lt;/dd&gt;&lt;dt&gt;Tile size (TILE_SIZE; m, default 0 = automatic)&lt;/dt&gt;&lt;dd&gt;Side of each tile, snapped to a multiple of the cloth resolution, so that the tiles&apos; DTMs lie on one grid. 0 chooses the largest tile whose buffered points need about 2 GiB of memory at the inputs&apos; density. A tile size whose estimate exceeds the memory of a Dask worker is refused before any work.&lt;/dd&gt;&lt;dt&gt;Buffer around each tile (BUFFER; m, default 30)&lt;/dt&gt;&lt;dd&gt;Points this far around a tile are read with it but not kept. The cloth simulation is not local: the cloth at a tile&apos;s edge lacks its neighbours, and the edge effect fades over a few tens of metres (at least 10 cloth cells; on generated plantations the labels of a 20 m buffer agreed with one run over the whole area on 99.94 % of the points, 99.96 % at 40 m). Built-up areas need more: on real lidar of a suburb, 94.6 % at 30 m and 99.6 % at 60 m, because over buildings and their data gaps the edge effect reaches further; use 60 m or more there. A buffer below 10 cloth cells (at least 20 m) is warned about.&lt;/dd&gt;&lt;dt&gt;Workers (WORKERS, default 0 = one per core)&lt;/dt&gt;&lt;dd&gt;Worker processes of the local Dask cluster, one thread each. Each needs the memory of one tile; use fewer workers than cores when memory is short.&lt;/dd&gt;&lt;dt&gt;Dask scheduler address (SCHEDULER, optional, default empty)&lt;/dt&gt;&lt;dd&gt;The address of a running Dask cluster, for example tcp://scheduler.example.org:8786: the tiles then run on its workers, which need Grove&apos;s core and must see the input and output folders at the same paths (see docs/guide_large_areas.md). Empty: the cores of this computer.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Output folder&lt;/b&gt; (OUTPUT_FOLDER): one classified .laz per tile, named by its south-west corner (x_y.laz), holding the tile&apos;s own points with every dimension, ground class 2, off-ground class 1 and HeightAboveGround, as grove:csfground writes them. The folder is resumable: run again with the same inputs and parameters and only the missing tiles are redone. A folder holding another run&apos;s tiles is refused.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Cloth surface mosaic (DTM)&lt;/b&gt; (optional): the cloth at the centres of cells of the cloth resolution, snapped to multiples of it; a .vrt names a GDAL virtual mosaic of the per-tile GeoTIFFs (dtm/ in the output folder), any other name one tiled, compressed GeoTIFF.&lt;/li&gt;&lt;li&gt;TILES (number of tiles), POINTS (number of points), GROUND_COUNT and OFFGROUND_COUNT.&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;A tile that fails is tried once more; if it fails again, the algorithm names it and its reason, keeps the other tiles, and a rerun redoes only the missing ones. Cancel stops the workers; finished tiles are kept for a rerun.&lt;/p&gt;&lt;p&gt;Reference: Zhang, W. et al. (2016), An easy-to-use airborne LiDAR data filtering method based on cloth simulation, Remote Sensing 8(6), 501; tiles with buffers after Roussel, J.-R. et al. (2020), lidR: An R package for analysis of Airborne Laser Scanning (ALS) data, Remote Sensing of Environment 251, 112061.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Klassifiziert den Boden eines ganzen Betriebs (viele LAS/LAZ-Dateien, 10&lt;sup&gt;9&lt;/sup&gt; Punkte und mehr) mit dem Cloth Simulation Filter von &lt;i&gt;Boden klassifizieren (Tuchsimulation)&lt;/i&gt;, Kachel für Kachel, parallel auf Dask, wie es der LAScatalog von lidR tut: ein regelmäßiges Kachelraster, jede Kachel wird mit einem Puffer aus jeder Datei gelesen, die sie überlappt (gestreamt, keine Datei wird vollständig geladen), der Algorithmus für einzelne Punktwolken läuft auf der gepufferten Kachel, und nur die eigenen Punkte der Kachel werden behalten, sodass sich die klassifizierten Kacheln nahtlos zusammenfügen.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Punktwolken (INPUT)&lt;/dt&gt;&lt;dd&gt;Ein Ordner mit .las/.laz-Dateien oder mehrere Dateien in einem einzigen projizierten KBS (Dateien in verschiedenen KBS werden abgelehnt: Grove reprojiziert nichts). Vor Beginn der Arbeit werden nur die Header gelesen, sodass ein beschädigter Header unter Nennung der Datei abgelehnt wird; COPC-Dateien werden mit räumlichen Abfragen gelesen.&lt;/dd&gt;&lt;dt&gt;Szene (Standard Relief), Tuchauflösung (m, Standard 2.0), Klassifizierungsschwellenwert (m, Standard 0.5), Maximale Iterationen (Standard 500), Zeitschritt (erweitert, Standard 0.65), Hangglättung (Standard aus)&lt;/dt&gt;&lt;dd&gt;Wie in grove:csfground.&lt;/dd&gt;&lt;dt&gt;Kachelgröße (TILE_SIZE; m, Standard 0 = automatisch)&lt;/dt&gt;&lt;dd&gt;Seitenlänge jeder Kachel, auf ein Vielfaches der Tuchauflösung gerundet, sodass die DGMs der Kacheln auf einem gemeinsamen Raster liegen. 0 wählt die größte Kachel, deren gepufferte Punkte bei der Dichte der Eingaben etwa 2 GiB Arbeitsspeicher benötigen. Eine Kachelgröße, deren Schätzung den Arbeitsspeicher eines Dask-Workers übersteigt, wird vor Beginn der Arbeit abgelehnt.&lt;/dd&gt;&lt;dt&gt;Puffer um jede Kachel (BUFFER; m, Standard 30)&lt;/dt&gt;&lt;dd&gt;Punkte in diesem Abstand um eine Kachel werden mit ihr gelesen, aber nicht behalten. Die Tuchsimulation ist nicht lokal: Dem Tuch am Rand einer Kachel fehlen seine Nachbarn, und der Randeffekt klingt erst über einige zehn Meter ab (mindestens 10 Tuchzellen; auf generierten Plantagen stimmten die Labels mit einem Puffer von 20 m bei 99.94 % der Punkte mit einem Lauf über das ganze Gebiet überein, bei 40 m bei 99.96 %). Bebaute Gebiete brauchen mehr: auf echten Lidar-Daten eines Vororts 94.6 % bei 30 m und 99.6 % bei 60 m, weil der Randeffekt über Gebäuden und ihren Datenlücken weiter reicht; verwenden Sie dort 60 m oder mehr. Bei einem Puffer unter 10 Tuchzellen (mindestens 20 m) wird gewarnt.&lt;/dd&gt;&lt;dt&gt;Worker-Prozesse (WORKERS, Standard 0 = einer je Kern)&lt;/dt&gt;&lt;dd&gt;Worker-Prozesse des lokalen Dask-Clusters mit je einem Thread. Jeder benötigt den Arbeitsspeicher einer Kachel; verwenden Sie weniger Worker als Kerne, wenn der Arbeitsspeicher knapp ist.&lt;/dd&gt;&lt;dt&gt;Adresse des Dask-Schedulers (SCHEDULER, optional, Standard leer)&lt;/dt&gt;&lt;dd&gt;Die Adresse eines laufenden Dask-Clusters, zum Beispiel tcp://scheduler.example.org:8786: Die Kacheln laufen dann auf dessen Workern, die den Kern von Grove benötigen und die Eingabe- und Ausgabeordner unter denselben Pfaden sehen müssen (siehe docs/guide_large_areas.md). Leer: die Kerne dieses Computers.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Ausgabeordner&lt;/b&gt; (OUTPUT_FOLDER): eine klassifizierte .laz-Datei je Kachel, benannt nach ihrer Südwestecke (x_y.laz), mit den eigenen Punkten der Kachel und allen Dimensionen, Bodenklasse 2, Nicht-Bodenklasse 1 und HeightAboveGround, so wie grove:csfground sie schreibt. Der Ordner ist fortsetzbar: Führen Sie den Algorithmus mit denselben Eingaben und Parametern erneut aus, dann werden nur die fehlenden Kacheln neu berechnet. Ein Ordner mit den Kacheln eines anderen Laufs wird abgelehnt.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Mosaik der Tuchoberfläche (DGM)&lt;/b&gt; (optional): das Tuch in den Mittelpunkten der Zellen der Tuchauflösung, auf Vielfache davon ausgerichtet; ein .vrt-Name ergibt ein virtuelles GDAL-Mosaik der GeoTIFFs je Kachel (dtm/ im Ausgabeordner), jeder andere Name ein gekacheltes, komprimiertes GeoTIFF.&lt;/li&gt;&lt;li&gt;TILES (Anzahl der Kacheln), POINTS (Anzahl der Punkte), GROUND_COUNT und OFFGROUND_COUNT.&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Eine fehlgeschlagene Kachel wird noch einmal versucht; schlägt sie erneut fehl, nennt der Algorithmus sie und den Grund, behält die anderen Kacheln, und ein erneuter Lauf berechnet nur die fehlenden neu. Abbrechen stoppt die Worker; fertige Kacheln bleiben für einen erneuten Lauf erhalten.&lt;/p&gt;&lt;p&gt;Literatur: Zhang, W. et al. (2016), An easy-to-use airborne LiDAR data filtering method based on cloth simulation, Remote Sensing 8(6), 501; Kacheln mit Puffern nach Roussel, J.-R. et al. (2020), lidR: An R package for analysis of Airborne Laser Scanning (ALS) data, Remote Sensing of Environment 251, 112061.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>DetectionAccuracyAlgorithm</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="24"/>
        <source>Tree detection accuracy</source>
        <translation>Erfassungsgenauigkeit der Baumerkennung</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="57"/>
        <source>Detected trees</source>
        <translation>Erkannte Bäume</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="59"/>
        <source>Height field of detected trees</source>
        <translation>Höhenfeld der erkannten Bäume</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="62"/>
        <source>Reference trees</source>
        <translation>Referenzbäume</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="64"/>
        <source>Height field of reference trees</source>
        <translation>Höhenfeld der Referenzbäume</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="67"/>
        <source>Search radius (m)</source>
        <translation>Suchradius (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="70"/>
        <source>Trees by status</source>
        <translation>Bäume nach Status</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="72"/>
        <source>Accuracy report</source>
        <translation>Genauigkeitsbericht</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="72"/>
        <source>HTML files (*.html)</source>
        <translation>HTML-Dateien (*.html)</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="89"/>
        <source>The {0} layer could not be read.</source>
        <translation>Der Layer {0} konnte nicht gelesen werden.</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="92"/>
        <source>The {0} layer has {1} geometries; it must be a point layer (one point per tree). Convert polygons to points first, e.g. with &apos;Centroids&apos;.</source>
        <translation>Der Layer {0} hat {1}-Geometrien; er muss ein Punktlayer sein (ein Punkt je Baum). Wandeln Sie Polygone zuerst in Punkte um, z. B. mit 'Zentroide'.</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="100"/>
        <source>The {0} layer has no field &apos;{1}&apos;.</source>
        <translation>Der Layer {0} hat kein Feld '{1}'.</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="103"/>
        <source>The height field &apos;{0}&apos; of the {1} layer is not numeric ({2}). Choose a numeric field, or convert it with the field calculator (to_real).</source>
        <translation>Das Höhenfeld '{0}' des Layers {1} ist nicht numerisch ({2}). Wählen Sie ein numerisches Feld oder wandeln Sie es mit dem Feldrechner um (to_real).</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="134"/>
        <source>{0} {1} features without geometry were skipped.</source>
        <translation>{0} Objekte des Layers {1} ohne Geometrie wurden übersprungen.</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="152"/>
        <source>The search radius must be more than 0 m, e.g. 2.</source>
        <translation>Der Suchradius muss größer als 0 m sein, z. B. 2.</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="159"/>
        <source>Both the detected and the reference layer are needed.</source>
        <translation>Sowohl der Layer der erkannten Bäume als auch der Referenzlayer werden benötigt.</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="164"/>
        <source>The detected trees are in a geographic CRS ({0}, degrees), so distances in metres cannot be measured. Reproject them to a projected CRS (for example the UTM zone of the site) with &apos;Reproject layer&apos;.</source>
        <translation>Die erkannten Bäume liegen in einem geographischen KBS ({0}, Grad), daher können keine Abstände in Metern gemessen werden. Reprojizieren Sie sie mit 'Layer reprojizieren' in ein projiziertes KBS (zum Beispiel die UTM-Zone des Gebiets).</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="173"/>
        <source>Reference trees reprojected from {0} to {1}.</source>
        <translation>Referenzbäume von {0} nach {1} reprojiziert.</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="178"/>
        <source>detected</source>
        <translation>der erkannten Bäume</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="180"/>
        <source>reference</source>
        <translation>der Referenzbäume</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="188"/>
        <source>The reference layer has no trees.</source>
        <translation>Der Referenzlayer enthält keine Bäume.</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="190"/>
        <source>The detected layer has no trees.</source>
        <translation>Der Layer der erkannten Bäume enthält keine Bäume.</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="196"/>
        <source>The reference and detected trees do not overlap (their extents are more than the search radius apart), so nothing can match. Check that both layers cover the same area and have the right CRS.</source>
        <translation>Referenzbäume und erkannte Bäume überlappen sich nicht (ihre Ausdehnungen liegen weiter als der Suchradius auseinander), daher kann nichts zugeordnet werden. Prüfen Sie, ob beide Layer dasselbe Gebiet abdecken und das richtige KBS haben.</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="206"/>
        <source>{0} references, {1} detections: {2} pairs, {3} omissions ({4:.1f} %), {5} commissions ({6:.1f} %); mapping accuracy {7:.3f}; mean position error {8:.2f} m.</source>
        <translation>{0} Referenzen, {1} Erkennungen: {2} Paare, {3} Auslassungen ({4:.1f} %), {5} Fehlerkennungen ({6:.1f} %); Kartierungsgenauigkeit {7:.3f}; mittlerer Lagefehler {8:.2f} m.</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="256"/>
        <source>The output layer could not be created.</source>
        <translation>Der Ausgabelayer konnte nicht erstellt werden.</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="260"/>
        <source>Detection status</source>
        <translation>Erkennungsstatus</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="38"/>
        <source>Correctly detected (matched pairs)</source>
        <translation>Richtig erkannt (zugeordnete Paare)</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="38"/>
        <source>Omission (unmatched references)</source>
        <translation>Auslassungen (nicht zugeordnete Referenzen)</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="38"/>
        <source>Commission (unmatched detections)</source>
        <translation>Fehlerkennungen (nicht zugeordnete Erkennungen)</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="38"/>
        <source>Omission (% of references)</source>
        <translation>Auslassungen (% der Referenzen)</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="38"/>
        <source>Commission (% of detections)</source>
        <translation>Fehlerkennungen (% der Erkennungen)</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="38"/>
        <source>Mapping accuracy (fraction 0-1)</source>
        <translation>Kartierungsgenauigkeit (Anteil 0-1)</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="38"/>
        <source>Mean height difference (m)</source>
        <translation>Mittlere Höhendifferenz (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="38"/>
        <source>Mean position error (m)</source>
        <translation>Mittlerer Lagefehler (m)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="25"/>
        <source>&lt;p&gt;Compares detected trees (for example from &lt;i&gt;Detect trees by pouring&lt;/i&gt; or the palm inventory) with reference trees measured in the field or digitised, as in Kattenborn et al. (2014). Each detection is paired with at most one reference within the search radius, and each reference with at most one detection.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Matching&lt;/b&gt; is optimal, not nearest-first: first the largest number of pairs, then, among those, the smallest total distance (Hungarian algorithm). Greedy nearest-first matching can lose pairs when a detection&apos;s nearest reference could have been matched elsewhere; this cannot.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Detected trees&lt;/dt&gt;&lt;dd&gt;A point layer in a projected CRS (metres).&lt;/dd&gt;&lt;dt&gt;Height field of detected trees (optional)&lt;/dt&gt;&lt;dd&gt;A numeric field, e.g. &lt;i&gt;height&lt;/i&gt;.&lt;/dd&gt;&lt;dt&gt;Reference trees&lt;/dt&gt;&lt;dd&gt;A point layer in any CRS; it is reprojected to the CRS of the detected trees.&lt;/dd&gt;&lt;dt&gt;Height field of reference trees (optional)&lt;/dt&gt;&lt;dd&gt;A numeric field. With both height fields the mean height difference is computed.&lt;/dd&gt;&lt;dt&gt;Search radius (m, default 2.0)&lt;/dt&gt;&lt;dd&gt;Largest distance of a pair; 2 m as in the paper. Use about a third of the typical tree spacing.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Trees by status&lt;/b&gt;: a point layer with every reference and every detected tree: &lt;i&gt;source&lt;/i&gt; (reference / detected), &lt;i&gt;feature_id&lt;/i&gt;, &lt;i&gt;status&lt;/i&gt; (&lt;b&gt;detected&lt;/b&gt;: part of a pair; &lt;b&gt;omission&lt;/b&gt;: a reference without a detection; &lt;b&gt;commission&lt;/b&gt;: a detection without a reference), &lt;i&gt;match_id&lt;/i&gt; (feature id of the partner), &lt;i&gt;distance&lt;/i&gt; (m), &lt;i&gt;dh&lt;/i&gt; (detected minus reference height, m) and &lt;i&gt;height&lt;/i&gt;. Optionally an HTML &lt;b&gt;accuracy report&lt;/b&gt; with the numbers and a map of the trees coloured by status.&lt;/p&gt;&lt;p&gt;Numbers (also usable in models): N_REFERENCE, N_DETECTED, DETECTED (pairs), OMISSION, COMMISSION, OMISSION_PCT = omission / N_REFERENCE (%), COMMISSION_PCT = commission / N_DETECTED (%), MAPPING_ACCURACY = detected / (detected + omission + commission) as a fraction 0-1, MEAN_DH (m, detected minus reference, over pairs; negative = detections lower), MEAN_DPOS (m, over pairs).&lt;/p&gt;&lt;p&gt;Example: 615 references, 589 detections and 557 pairs give omission 9.4 %, commission 5.4 % and mapping accuracy 0.861, the paper&apos;s 100 m flight.&lt;/p&gt;&lt;p&gt;Reference: Kattenborn, T., Sperlich, M., Bataua, K. &amp; Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Vergleicht erkannte Bäume (zum Beispiel aus &lt;i&gt;Bäume per Pouring erkennen&lt;/i&gt; oder der Palmeninventur) mit im Feld gemessenen oder digitalisierten Referenzbäumen, wie bei Kattenborn et al. (2014). Jede Erkennung wird mit höchstens einer Referenz innerhalb des Suchradius gepaart und jede Referenz mit höchstens einer Erkennung.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Die Zuordnung&lt;/b&gt; ist optimal, nicht nach dem Prinzip „nächster zuerst“: zuerst die größte Anzahl von Paaren, dann unter diesen die kleinste Gesamtdistanz (Ungarische Methode). Eine gierige Zuordnung nach dem Prinzip „nächster zuerst“ kann Paare verlieren, wenn die nächste Referenz einer Erkennung anderweitig hätte zugeordnet werden können; diese hier nicht.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Erkannte Bäume&lt;/dt&gt;&lt;dd&gt;Ein Punktlayer in einem projizierten KBS (Meter).&lt;/dd&gt;&lt;dt&gt;Höhenfeld der erkannten Bäume (optional)&lt;/dt&gt;&lt;dd&gt;Ein numerisches Feld, z. B. &lt;i&gt;height&lt;/i&gt;.&lt;/dd&gt;&lt;dt&gt;Referenzbäume&lt;/dt&gt;&lt;dd&gt;Ein Punktlayer in einem beliebigen KBS; er wird in das KBS der erkannten Bäume reprojiziert.&lt;/dd&gt;&lt;dt&gt;Höhenfeld der Referenzbäume (optional)&lt;/dt&gt;&lt;dd&gt;Ein numerisches Feld. Mit beiden Höhenfeldern wird die mittlere Höhendifferenz berechnet.&lt;/dd&gt;&lt;dt&gt;Suchradius (m, Standard 2.0)&lt;/dt&gt;&lt;dd&gt;Größter Abstand eines Paares; 2 m wie in der Studie. Verwenden Sie etwa ein Drittel des typischen Baumabstands.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Bäume nach Status&lt;/b&gt;: ein Punktlayer mit jeder Referenz und jedem erkannten Baum: &lt;i&gt;source&lt;/i&gt; (reference / detected), &lt;i&gt;feature_id&lt;/i&gt;, &lt;i&gt;status&lt;/i&gt; (&lt;b&gt;detected&lt;/b&gt;: Teil eines Paares; &lt;b&gt;omission&lt;/b&gt;: eine Referenz ohne Erkennung; &lt;b&gt;commission&lt;/b&gt;: eine Erkennung ohne Referenz), &lt;i&gt;match_id&lt;/i&gt; (Objekt-ID des Partners), &lt;i&gt;distance&lt;/i&gt; (m), &lt;i&gt;dh&lt;/i&gt; (Höhe der Erkennung minus Referenzhöhe, m) und &lt;i&gt;height&lt;/i&gt;. Optional ein HTML-&lt;b&gt;Genauigkeitsbericht&lt;/b&gt; mit den Kennzahlen und einer Karte der nach Status eingefärbten Bäume.&lt;/p&gt;&lt;p&gt;Kennzahlen (auch in Modellen verwendbar): N_REFERENCE, N_DETECTED, DETECTED (Paare), OMISSION, COMMISSION, OMISSION_PCT = omission / N_REFERENCE (%), COMMISSION_PCT = commission / N_DETECTED (%), MAPPING_ACCURACY = detected / (detected + omission + commission) als Anteil 0-1, MEAN_DH (m, Erkennung minus Referenz, über die Paare; negativ = Erkennungen niedriger), MEAN_DPOS (m, über die Paare).&lt;/p&gt;&lt;p&gt;Beispiel: 615 Referenzen, 589 Erkennungen und 557 Paare ergeben 9.4 % Auslassungen, 5.4 % Fehlerkennungen und eine Kartierungsgenauigkeit von 0.861, der Flug der Studie in 100 m Höhe.&lt;/p&gt;&lt;p&gt;Literatur: Kattenborn, T., Sperlich, M., Bataua, K. &amp; Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../algorithms/detection_accuracy.py" line="168"/>
        <source>detected trees</source>
        <translation>erkannte Bäume</translation>
    </message>
</context>
<context>
    <name>GroveAlgorithm</name>
    <message>
        <location filename="../algorithms/_base.py" line="392"/>
        <source>Cancelled by the user; no output was written.</source>
        <translation>Vom Benutzer abgebrochen; es wurde keine Ausgabe geschrieben.</translation>
    </message>
    <message>
        <location filename="../algorithms/_base.py" line="398"/>
        <source>Out of memory. Use a coarser resolution, or split the cloud into tiles.</source>
        <translation>Nicht genug Arbeitsspeicher. Verwenden Sie eine gröbere Auflösung oder teilen Sie die Punktwolke in Kacheln auf.</translation>
    </message>
    <message>
        <location filename="../algorithms/_base.py" line="76"/>
        <source>LAS/LAZ point clouds (*.las *.laz *.LAS *.LAZ)</source>
        <translation>LAS/LAZ-Punktwolken (*.las *.laz *.LAS *.LAZ)</translation>
    </message>
    <message>
        <location filename="../algorithms/_base.py" line="77"/>
        <source>LAZ point cloud (*.laz);;LAS point cloud (*.las)</source>
        <translation>LAZ-Punktwolke (*.laz);;LAS-Punktwolke (*.las)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="177"/>
        <source>Minimum tree height (m)</source>
        <translation>Minimale Baumhöhe (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="180"/>
        <source>Number of rays</source>
        <translation>Anzahl der Strahlen</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="181"/>
        <source>Top window radius (m)</source>
        <translation>Radius des Spitzenfensters (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="182"/>
        <source>Minimum prominence of a top (m)</source>
        <translation>Minimale Prominenz einer Baumspitze (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="184"/>
        <source>Merge tops closer than (m; 0 = off)</source>
        <translation>Baumspitzen zusammenführen, die näher liegen als (m; 0 = aus)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="186"/>
        <source>... unless their saddle is deeper than (m)</source>
        <translation>... außer ihr Sattel ist tiefer als (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="188"/>
        <source>Position: centroid of the top region this deep (m)</source>
        <translation>Position: Schwerpunkt des Spitzenbereichs dieser Tiefe (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="190"/>
        <source>Ray correction: rise that marks a saddle (m)</source>
        <translation>Strahlenkorrektur: Anstieg, der einen Sattel markiert (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="192"/>
        <source>Ray correction: radius tolerance (fraction)</source>
        <translation>Strahlenkorrektur: Radiustoleranz (Anteil)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="194"/>
        <source>Ray correction: sharpest border angle (degrees)</source>
        <translation>Strahlenkorrektur: spitzester Randwinkel (Grad)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="62"/>
        <source>The output &apos;{0}&apos; is used twice (or is the input). Give every output its own file name.</source>
        <translation>Die Ausgabe '{0}' wird doppelt verwendet (oder ist die Eingabe). Geben Sie jeder Ausgabe einen eigenen Dateinamen.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="28"/>
        <source>Occupancy probability</source>
        <translation>Belegungswahrscheinlichkeit</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="29"/>
        <source>Occupancy counts (n, k, posterior std)</source>
        <translation>Belegungszählungen (n, k, Posterior-Standardabweichung)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="30"/>
        <source>Grid {0} x {1} cells of {2:g} m; {3:.1%} observed; prior Beta({4:.4g}, {5:.4g}), prior mean {6:.4f}.</source>
        <translation>Raster {0} x {1} Zellen zu {2:g} m; {3:.1%} beobachtet; Prior Beta({4:.4g}, {5:.4g}), Prior-Mittelwert {6:.4f}.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="31"/>
        <source>ROS map: {0} (image {1})</source>
        <translation>ROS-Karte: {0} (Bild {1})</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="32"/>
        <source>{0} points lay outside the header&apos;s extent and were not counted.</source>
        <translation>{0} Punkte lagen außerhalb der Ausdehnung im Header und wurden nicht gezählt.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="33"/>
        <source>Only {0:.1f} points per observed cell on average ({1:.1%} of the cells observed): at this cell size the map is mostly its prior. Use a larger cell for this cloud, about {2:.2g} m or more.</source>
        <translation>Im Mittel nur {0:.1f} Punkte je beobachteter Zelle ({1:.1%} der Zellen beobachtet): Bei dieser Zellengröße besteht die Karte größtenteils aus ihrem Prior. Verwenden Sie für diese Punktwolke eine größere Zelle, etwa {2:.2g} m oder mehr.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="46"/>
        <source>Prior</source>
        <translation>Prior (A-priori-Verteilung)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="47"/>
        <source>Alpha (manual prior)</source>
        <translation>Alpha (manueller Prior)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="48"/>
        <source>Beta (manual prior)</source>
        <translation>Beta (manueller Prior)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="49"/>
        <source>Data-driven (from the cloud)</source>
        <translation>Datengetrieben (aus der Punktwolke)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="50"/>
        <source>Uniform Beta(1, 1)</source>
        <translation>Gleichverteilt Beta(1, 1)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="51"/>
        <source>Manual (Alpha, Beta)</source>
        <translation>Manuell (Alpha, Beta)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="55"/>
        <source>Counts (n, k, posterior std)</source>
        <translation>Zählungen (n, k, Posterior-Standardabweichung)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="56"/>
        <source>ROS map (map_server YAML)</source>
        <translation>ROS-Karte (map_server-YAML)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="52"/>
        <source>ROS free threshold</source>
        <translation>ROS-Schwellenwert frei</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="53"/>
        <source>ROS occupied threshold</source>
        <translation>ROS-Schwellenwert belegt</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="61"/>
        <source>ROS map YAML (*.yaml)</source>
        <translation>ROS-Karten-YAML (*.yaml)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="57"/>
        <source>Prior alpha used</source>
        <translation>Verwendetes Prior-Alpha</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="58"/>
        <source>Prior beta used</source>
        <translation>Verwendetes Prior-Beta</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="59"/>
        <source>Share of cells observed</source>
        <translation>Anteil beobachteter Zellen</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="60"/>
        <source>Cells in the grid</source>
        <translation>Zellen im Raster</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="63"/>
        <source>No occupancy map output was given. Choose a .tif file.</source>
        <translation>Es wurde keine Ausgabe für die Belegungskarte angegeben. Wählen Sie eine .tif-Datei.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="65"/>
        <source>Ray-based crown correction</source>
        <translation>Strahlenbasierte Kronenkorrektur</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="35"/>
        <source>Tree tops</source>
        <translation>Baumspitzen</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="34"/>
        <source>The tree output could not be created. Check its file name and format.</source>
        <translation>Die Baumausgabe konnte nicht erstellt werden. Prüfen Sie Dateiname und Format.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="36"/>
        <source>Crowns</source>
        <translation>Kronen</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="37"/>
        <source>Crown segments</source>
        <translation>Kronensegmente</translation>
    </message>
    <message>
        <location filename="../algorithms/_base.py" line="401"/>
        <source>A file could not be read or written ({0}); no output was kept. Check the free disk space and the permissions of the input and output folders.</source>
        <translation>Eine Datei konnte nicht gelesen oder geschrieben werden ({0}); es wurde keine Ausgabe behalten. Prüfen Sie den freien Speicherplatz und die Berechtigungen der Eingabe- und Ausgabeordner.</translation>
    </message>
    <message>
        <location filename="../algorithms/_base.py" line="108"/>
        <source>Grove needs the Python package(s) {names}, which QGIS&apos;s Python cannot import.
- Windows (OSGeo4W / QGIS installer): open the &apos;OSGeo4W Shell&apos; and run &apos;python -m pip install {names}&apos;.
- macOS: run &apos;/Applications/QGIS.app/Contents/MacOS/bin/python3 -m pip install {names}&apos;.
- Debian/Ubuntu: &apos;sudo apt install python3-scipy python3-sklearn&apos; and &apos;python3 -m pip install --user --break-system-packages {names}&apos; (Debian 12 and Ubuntu 23.04 or later refuse pip without --break-system-packages).
Then restart QGIS.</source>
        <translation>Grove benötigt das/die Python-Paket(e) {names}, die das Python von QGIS nicht importieren kann.
- Windows (OSGeo4W / QGIS-Installer): Öffnen Sie die 'OSGeo4W Shell' und führen Sie 'python -m pip install {names}' aus.
- macOS: Führen Sie '/Applications/QGIS.app/Contents/MacOS/bin/python3 -m pip install {names}' aus.
- Debian/Ubuntu: 'sudo apt install python3-scipy python3-sklearn' und 'python3 -m pip install --user --break-system-packages {names}' (Debian 12 und Ubuntu ab 23.04 lehnen pip ohne --break-system-packages ab).
Starten Sie QGIS danach neu.</translation>
    </message>
    <message>
        <location filename="../algorithms/_base.py" line="351"/>
        <source>The input has no CRS; its coordinates are taken as metres and the outputs have no CRS either. Assign one in the LAS header (e.g. with PDAL or CloudCompare) to georeference them.</source>
        <translation>Die Eingabe hat kein KBS; ihre Koordinaten werden als Meter genommen, und auch die Ausgaben haben kein KBS. Weisen Sie im LAS-Header eines zu (z. B. mit PDAL oder CloudCompare), um sie zu georeferenzieren.</translation>
    </message>
    <message>
        <location filename="../algorithms/_base.py" line="356"/>
        <source>The CRS is measured in {0} ({1:g} m; heights in {2}, {3:g} m): the lengths you gave in metres are converted, Grove computes in metres, and rasters and point attributes are written in the CRS&apos;s units. Heights, areas and distances in tables and reports are in metres.</source>
        <translation>Das KBS misst in {0} ({1:g} m; Höhen in {2}, {3:g} m): Die in Metern angegebenen Längen werden umgerechnet, Grove rechnet in Metern, und Raster und Punktattribute werden in den Einheiten des KBS geschrieben. Höhen, Flächen und Abstände in Tabellen und Berichten sind in Metern.</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="27"/>
        <source>Steep slope</source>
        <translation>Steilhang</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="27"/>
        <source>Relief</source>
        <translation>Relief</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="27"/>
        <source>Flat</source>
        <translation>Flach</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="54"/>
        <source>Occupancy map</source>
        <translation>Belegungskarte</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="38"/>
        <source>Classifying the ground</source>
        <translation>Boden wird klassifiziert</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="39"/>
        <source>Reading {0}</source>
        <translation>Lese {0}</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="40"/>
        <source>{0} ground and {1} off-ground points ({2} left out as noise or withheld).</source>
        <translation>{0} Boden- und {1} Nicht-Bodenpunkte ({2} als Rauschen oder zurückgehalten ausgelassen).</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="41"/>
        <source>Writing {0}</source>
        <translation>Schreibe {0}</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="42"/>
        <source>{0} cloth simulation iterations.</source>
        <translation>{0} Iterationen der Tuchsimulation.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="43"/>
        <source>Cloth simulation (CSF, as the paper)</source>
        <translation>Tuchsimulation (CSF, wie in der Veröffentlichung)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="44"/>
        <source>Adaptive (grove:classifyground)</source>
        <translation>Adaptiv (grove:classifyground)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="178"/>
        <source>Maximum crown radius (m; 0 = automatic)</source>
        <translation>Maximaler Kronenradius (m; 0 = automatisch)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="197"/>
        <source>Automatic smoothing: sigma as a fraction of the crown spacing</source>
        <translation>Automatische Glättung: Sigma als Anteil des Kronenabstands</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="200"/>
        <source>Crown spacing when it cannot be estimated (m)</source>
        <translation>Kronenabstand, wenn er nicht geschätzt werden kann (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="202"/>
        <source>Top window as a fraction of the crown spacing (0 = use the radius)</source>
        <translation>Spitzenfenster als Anteil des Kronenabstands (0 = Radius verwenden)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="205"/>
        <source>Shape merging: largest merged crown (squared crown spacings; 0 = off)</source>
        <translation>Formbasierte Zusammenführung: größte zusammengeführte Krone (quadrierte Kronenabstände; 0 = aus)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="208"/>
        <source>Shape merging: largest elongation of a merged crown</source>
        <translation>Formbasierte Zusammenführung: größte Streckung einer zusammengeführten Krone</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="210"/>
        <source>Shape merging: deepest saddle crossed (m)</source>
        <translation>Formbasierte Zusammenführung: tiefster überquerter Sattel (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="212"/>
        <source>Fragments: largest crown joined to a higher one (squared crown spacings; 0 = off)</source>
        <translation>Fragmente: größte Krone, die einer höheren angeschlossen wird (quadrierte Kronenabstände; 0 = aus)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="216"/>
        <source>Fragments: largest distance to the higher top (crown spacings)</source>
        <translation>Fragmente: größter Abstand zur höheren Spitze (Kronenabstände)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="219"/>
        <source>Blob markers: Laplacian-of-Gaussian sigma as a fraction of the crown spacing (0 = off)</source>
        <translation>Blob-Marker: Sigma des Laplacian of Gaussian als Anteil des Kronenabstands (0 = aus)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="301"/>
        <source>Coarse cloth resolution (m)</source>
        <translation>Grobe Tuchauflösung (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="301"/>
        <source>Tolerance below the coarse cloth (m)</source>
        <translation>Toleranz unter dem groben Tuch (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="301"/>
        <source>Maximum height above ground (m)</source>
        <translation>Maximale Höhe über Grund (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="301"/>
        <source>Fine cloth resolution (m)</source>
        <translation>Feine Tuchauflösung (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="301"/>
        <source>Fine classification threshold (m)</source>
        <translation>Feiner Klassifizierungsschwellenwert (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="301"/>
        <source>Cell size (m)</source>
        <translation>Zellengröße (m)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="66"/>
        <source>Ground under the height band</source>
        <translation>Boden unter dem Höhenband</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="67"/>
        <source>Coarse scene</source>
        <translation>Grobe Szene</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="68"/>
        <source>Neighbourhood prior strength (points, with the refinement; 0 = off)</source>
        <translation>Stärke des Nachbarschafts-Priors (Punkte, mit der Verfeinerung; 0 = aus)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="71"/>
        <source>Grove refinement: smoothed fine cloth with a vote of the plain one</source>
        <translation>Grove-Verfeinerung: geglättetes feines Tuch mit Mitsprache des ungeglätteten</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="72"/>
        <source>Remove the site&apos;s mean tilt before the cloths (with the refinement)</source>
        <translation>Mittlere Neigung des Gebiets vor den Tuchsimulationen entfernen (mit der Verfeinerung)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="79"/>
        <source>Point clouds (LAS/LAZ files or a folder)</source>
        <translation>Punktwolken (LAS/LAZ-Dateien oder ein Ordner)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="80"/>
        <source>Tile size (m; 0 = automatic)</source>
        <translation>Kachelgröße (m; 0 = automatisch)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="81"/>
        <source>Buffer around each tile (m)</source>
        <translation>Puffer um jede Kachel (m)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="82"/>
        <source>Workers (0 = one per core)</source>
        <translation>Worker-Prozesse (0 = einer je Kern)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="83"/>
        <source>Dask scheduler address (empty = this computer)</source>
        <translation>Adresse des Dask-Schedulers (leer = dieser Computer)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="84"/>
        <source>Output folder (tiles; resumable)</source>
        <translation>Ausgabeordner (Kacheln; fortsetzbar)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="85"/>
        <source>Number of tiles</source>
        <translation>Anzahl der Kacheln</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="86"/>
        <source>Number of points</source>
        <translation>Anzahl der Punkte</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="87"/>
        <source>No input was given. Choose a folder of LAS/LAZ files or several files.</source>
        <translation>Es wurde keine Eingabe angegeben. Wählen Sie einen Ordner mit LAS/LAZ-Dateien oder mehrere Dateien.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="88"/>
        <source>The buffer of {0:g} m is less than the {1:g} m these parameters need: results near the tiles&apos; edges may differ from a run over the whole area. Use BUFFER {1:g} or more.</source>
        <translation>Der Puffer von {0:g} m ist kleiner als die {1:g} m, die diese Parameter benötigen: Ergebnisse nahe den Kachelrändern können von einem Lauf über das ganze Gebiet abweichen. Verwenden Sie BUFFER {1:g} oder mehr.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="77"/>
        <source>palm classes</source>
        <translation>Palmenklassen</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="78"/>
        <source>ground classes</source>
        <translation>Bodenklassen</translation>
    </message>
    <message>
        <location filename="../algorithms/_base.py" line="446"/>
        <source>Crown spacing estimated from the CHM: {0:.2f} m.</source>
        <translation>Aus dem Kronenhöhenmodell geschätzter Kronenabstand: {0:.2f} m.</translation>
    </message>
    <message>
        <location filename="../algorithms/_base.py" line="450"/>
        <source>The canopy shows a planting grid: {0:.1f} m² per tree (a spacing of {1:.2f} m).</source>
        <translation>Das Kronendach zeigt ein Pflanzraster: {0:.1f} m² je Baum (ein Abstand von {1:.2f} m).</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="174"/>
        <source>Gaussian smoothing window (m; sigma = window / 6; 0 = automatic)</source>
        <translation>Gauß-Glättungsfenster (m; Sigma = Fenster / 6; 0 = automatisch)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="75"/>
        <source>SMOOTHING_SIZE is {0:g} m (sigma {1:.2f} m), wide enough to merge neighbouring crowns. It is a length in metres since Grove 0.1.0, no longer a number of pixels: 11 px at 0.25 m are 2.75 m; 0 chooses it from the crowns.</source>
        <translation>SMOOTHING_SIZE ist {0:g} m (Sigma {1:.2f} m), breit genug, um benachbarte Kronen zu verschmelzen. Seit Grove 0.1.0 ist es eine Länge in Metern, keine Anzahl von Pixeln mehr: 11 px bei 0.25 m sind 2.75 m; 0 wählt es nach den Kronen.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="76"/>
        <source>RESOLUTION is {0:g} m. The palm defaults were chosen on canopy height models of 0.25 m cells; on coarser ones the crown spacing is estimated too small where crowns touch (at 0.5 m the worst of 96 test plantations fell from 0.93 to 0.79 in mapping accuracy). Keep 0.25 m unless the cloud is too sparse for it.</source>
        <translation>RESOLUTION ist {0:g} m. Die Standardwerte für Palmen wurden auf Kronenhöhenmodellen mit Zellen von 0.25 m gewählt; auf gröberen wird der Kronenabstand dort, wo sich Kronen berühren, zu klein geschätzt (bei 0.5 m fiel die Kartiergenauigkeit der schlechtesten von 96 Testplantagen von 0.93 auf 0.79). Behalten Sie 0.25 m bei, sofern die Punktwolke dafür nicht zu dünn ist.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="45"/>
        <source>Check the cloth&apos;s terrain for the heights (adaptive filter)</source>
        <translation>Gelände des Tuchs für die Höhen prüfen (adaptiver Filter)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="69"/>
        <source>Obstacle sides: height step to a neighbouring obstacle (m, with the refinement; 0 = off)</source>
        <translation>Hindernisseiten: Höhenstufe zu einem benachbarten Hindernis (m, mit der Verfeinerung; 0 = aus)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="227"/>
        <source>Markers without a top: a marker this far from every top is a tree (crown spacings; 0 = off)</source>
        <translation>Marker ohne Spitze: ein Marker so weit von jeder Spitze ist ein Baum (Kronenabstände; 0 = aus)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="231"/>
        <source>Markers without a top: ... this far below the top beside it (m)</source>
        <translation>Marker ohne Spitze: ... so weit unter der Spitze daneben (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="223"/>
        <source>Closest tops of two trees (crown spacings at their height; 0 = off)</source>
        <translation>Nächste Spitzen zweier Bäume (Kronenabstände auf ihrer Höhe; 0 = aus)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="73"/>
        <source>Fine cloth over the heights above the band&apos;s ground (with the refinement)</source>
        <translation>Feines Tuch über den Höhen über dem Boden des Höhenbands (mit der Verfeinerung)</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="238"/>
        <source>Low crowns: a second pour this far below the minimum height (m; 0 = off)</source>
        <translation>Niedrige Kronen: ein zweiter Pouring-Durchgang so weit unter der Mindesthöhe (m; 0 = aus)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="70"/>
        <source>Low vegetation: minimum obstacle height (m, with the refinement; 0 = off)</source>
        <translation>Niedriger Bewuchs: Mindesthöhe von Hindernissen (m, mit der Verfeinerung; 0 = aus)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="64"/>
        <source>Automatic smoothing: scales to choose from per scene (comma list; empty = the smoothing scale alone)</source>
        <translation>Automatische Glättung: Maßstäbe zur Auswahl je Szene (Kommaliste; leer = der Glättungsmaßstab allein)</translation>
    </message>
    <message>
        <location filename="../algorithms/_base.py" line="454"/>
        <source>Smoothing chosen per scene (SMOOTHING_SCALE against SMOOTHING_CHOICES): sigma {0:g} crown spacings ({1:.2f} m).</source>
        <translation>Glättung je Szene gewählt (SMOOTHING_SCALE gegen SMOOTHING_CHOICES): Sigma {0:g} Kronenabstände ({1:.2f} m).</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="74"/>
        <source>SMOOTHING_SIZE is fixed ({0:g} m): SMOOTHING_CHOICES is not used (it chooses the automatic smoothing).</source>
        <translation>SMOOTHING_SIZE ist fest ({0:g} m): SMOOTHING_CHOICES wird nicht verwendet (es wählt die automatische Glättung).</translation>
    </message>
    <message>
        <location filename="../algorithms/_base.py" line="429"/>
        <source>Low vegetation: {0} off-ground points with nothing {1:g} m high within {2:g} m counted as ground (MIN_OBSTACLE_HEIGHT; 0 turns this off).</source>
        <translation>Niedriger Bewuchs: {0} Nicht-Bodenpunkte, in deren Umkreis von {2:g} m nichts {1:g} m hoch ist, als Boden gezählt (MIN_OBSTACLE_HEIGHT; 0 schaltet das ab).</translation>
    </message>
    <message>
        <location filename="../algorithms/_params.py" line="234"/>
        <source>Gap tops: canopy this far from every tree gets a tree (crown spacings; 0 = off)</source>
        <translation>Lückenspitzen: Kronendach so weit von jedem Baum erhält einen Baum (Kronenabstände; 0 = aus)</translation>
    </message>
    <message>
        <location filename="../algorithms/_base.py" line="437"/>
        <source>Gap tops: {0} added where the canopy lay more than {1:g} crown spacings ({2:.2f} m) from every tree (GAP_DISTANCE; 0 turns this off).</source>
        <translation>Lückenspitzen: {0} hinzugefügt, wo das Kronendach mehr als {1:g} Kronenabstände ({2:.2f} m) von jedem Baum entfernt lag (GAP_DISTANCE; 0 schaltet das ab).</translation>
    </message>
</context>
<context>
    <name>GroveErrors</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="91"/>
        <source>No input point cloud was given. Choose a .las or .laz file.</source>
        <translation>Es wurde keine Eingabe-Punktwolke angegeben. Wählen Sie eine .las- oder .laz-Datei.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="92"/>
        <source>The input file &apos;{path}&apos; does not exist. Check the path.</source>
        <translation>Die Eingabedatei '{path}' existiert nicht. Prüfen Sie den Pfad.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="93"/>
        <source>The input &apos;{path}&apos; is not a file. Choose a .las or .laz file.</source>
        <translation>Die Eingabe '{path}' ist keine Datei. Wählen Sie eine .las- oder .laz-Datei.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="94"/>
        <source>The input file &apos;{path}&apos; cannot be read ({reason}). Check its permissions.</source>
        <translation>Die Eingabedatei '{path}' kann nicht gelesen werden ({reason}). Prüfen Sie ihre Zugriffsrechte.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="95"/>
        <source>The file &apos;{path}&apos; is not a LAS/LAZ point cloud (it does not start with the &apos;LASF&apos; signature). Convert it to LAS or LAZ first, for example with PDAL or CloudCompare.</source>
        <translation>Die Datei '{path}' ist keine LAS/LAZ-Punktwolke (sie beginnt nicht mit der Signatur 'LASF'). Wandeln Sie sie zuerst in LAS oder LAZ um, zum Beispiel mit PDAL oder CloudCompare.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="96"/>
        <source>The point cloud &apos;{path}&apos; could not be read: {reason}. The file may be damaged or truncated; try opening it in CloudCompare or re-exporting it.</source>
        <translation>Die Punktwolke '{path}' konnte nicht gelesen werden: {reason}. Die Datei ist vielleicht beschädigt oder abgeschnitten; öffnen Sie sie zur Probe in CloudCompare oder exportieren Sie sie neu.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="97"/>
        <source>No output file was given. Choose a .las or .laz destination.</source>
        <translation>Es wurde keine Ausgabedatei angegeben. Wählen Sie ein .las- oder .laz-Ziel.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="98"/>
        <source>The output &apos;{path}&apos; must end in .las or .laz. Choose a point-cloud file name.</source>
        <translation>Die Ausgabe '{path}' muss auf .las oder .laz enden. Wählen Sie einen Punktwolken-Dateinamen.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="99"/>
        <source>The output &apos;{path}&apos; is the input file. Grove never overwrites its input: choose another output file name.</source>
        <translation>Die Ausgabe '{path}' ist die Eingabedatei. Grove überschreibt seine Eingabe nie: Wählen Sie einen anderen Ausgabedateinamen.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="100"/>
        <source>Two outputs are the same file &apos;{path}&apos;. Choose a different file for each.</source>
        <translation>Zwei Ausgaben sind dieselbe Datei '{path}'. Wählen Sie für jede eine eigene Datei.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="101"/>
        <source>The output folder &apos;{folder}&apos; does not exist. Create it or choose another folder.</source>
        <translation>Der Ausgabeordner '{folder}' existiert nicht. Legen Sie ihn an oder wählen Sie einen anderen Ordner.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="102"/>
        <source>The output folder &apos;{folder}&apos; cannot be written to. Choose a folder you have write permission for.</source>
        <translation>In den Ausgabeordner '{folder}' kann nicht geschrieben werden. Wählen Sie einen Ordner, für den Sie Schreibrechte haben.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="103"/>
        <source>The Python package &apos;{package}&apos; is missing. Install it in QGIS&apos;s Python with &apos;python3 -m pip install {package}&apos;.</source>
        <translation>Das Python-Paket '{package}' fehlt. Installieren Sie es im Python von QGIS mit 'python3 -m pip install {package}'.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="104"/>
        <source>The point cloud &apos;{path}&apos; has no points. Choose a cloud with points.</source>
        <translation>Die Punktwolke '{path}' hat keine Punkte. Wählen Sie eine Punktwolke mit Punkten.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="105"/>
        <source>The point cloud has no points. Choose a cloud with points.</source>
        <translation>Die Punktwolke hat keine Punkte. Wählen Sie eine Punktwolke mit Punkten.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="106"/>
        <source>Every point is classified as noise (7, 18) or withheld, so there is nothing to classify. Reset the classification of the cloud first.</source>
        <translation>Jeder Punkt ist als Rauschen (7, 18) klassifiziert oder zurückgehalten (withheld), es gibt also nichts zu klassifizieren. Setzen Sie zuerst die Klassifizierung der Punktwolke zurück.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="107"/>
        <source>{count} point(s) have coordinates that are not finite numbers (NaN or infinite). Remove them first, for example with PDAL&apos;s filters.range.</source>
        <translation>{count} Punkt(e) haben Koordinaten, die keine endlichen Zahlen sind (NaN oder unendlich). Entfernen Sie sie zuerst, zum Beispiel mit filters.range von PDAL.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="108"/>
        <source>Only {count} point(s) are usable; at least {minimum} are needed. Choose a larger cloud.</source>
        <translation>Nur {count} Punkt(e) sind verwendbar; mindestens {minimum} werden benötigt. Wählen Sie eine größere Punktwolke.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="109"/>
        <source>The points have no horizontal extent (they all lie on one vertical line). Choose a cloud that covers an area.</source>
        <translation>Die Punkte haben keine horizontale Ausdehnung (sie liegen alle auf einer senkrechten Linie). Wählen Sie eine Punktwolke, die eine Fläche abdeckt.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="110"/>
        <source>Class {code} cannot be stored in LAS point format {format} (classes 0-31 only). Convert the cloud to point format 6 or later.</source>
        <translation>Die Klasse {code} kann im LAS-Punktformat {format} nicht gespeichert werden (nur Klassen 0-31). Wandeln Sie die Punktwolke in Punktformat 6 oder höher um.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="111"/>
        <source>The {what} is in a geographic CRS ({crs}), whose units are degrees, but Grove&apos;s lengths are metres. Reproject it to a projected CRS first (for example UTM), e.g. with PDAL (&apos;pdal translate in.laz out.laz reprojection --filters.reprojection.out_srs=EPSG:32632&apos;) or &apos;las2las&apos;.</source>
        <translation>Die Eingabe ({what}) liegt in einem geographischen KBS ({crs}), dessen Einheit Grad ist, doch Groves Längen sind Meter. Reprojizieren Sie sie zuerst in ein projiziertes KBS (zum Beispiel UTM), z. B. mit PDAL ('pdal translate in.laz out.laz reprojection --filters.reprojection.out_srs=EPSG:32632') oder 'las2las'.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="112"/>
        <source>The {what}&apos;s CRS has the unit &apos;{unit}&apos;, which Grove cannot convert to metres. Reproject it to a CRS in metres or feet first.</source>
        <translation>Das KBS der Eingabe ({what}) hat die Einheit '{unit}', die Grove nicht in Meter umrechnen kann. Reprojizieren Sie sie zuerst in ein KBS in Metern oder Fuß.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="114"/>
        <source>{name} must be a positive number, e.g. {example}.</source>
        <translation>{name} muss eine positive Zahl sein, z. B. {example}.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="115"/>
        <source>{name} must be 0 or more, e.g. {example}.</source>
        <translation>{name} muss 0 oder größer sein, z. B. {example}.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="116"/>
        <source>{name} must be a whole number of at least {minimum}, e.g. {example}.</source>
        <translation>{name} muss eine ganze Zahl von mindestens {minimum} sein, z. B. {example}.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="117"/>
        <source>The {what} &apos;{text}&apos; contains &apos;{item}&apos;, which is not a class number. Give class codes separated by commas, for example &apos;2&apos; or &apos;7,18&apos;.</source>
        <translation>Die Angabe '{text}' ({what}) enthält '{item}', das keine Klassennummer ist. Geben Sie Klassencodes durch Kommas getrennt an, zum Beispiel '2' oder '7,18'.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="118"/>
        <source>The class {code} in the {what} is outside 0-255. LAS classes are 0-255.</source>
        <translation>Die Klasse {code} ({what}) liegt außerhalb von 0-255. LAS-Klassen sind 0-255.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="119"/>
        <source>At least two classes are needed to train a classifier (got {n}). List the codes to learn, e.g. &apos;2,4,5&apos; for ground, other vegetation and palms.</source>
        <translation>Zum Trainieren eines Klassifikators werden mindestens zwei Klassen benötigt (angegeben: {n}). Nennen Sie die zu lernenden Codes, z. B. '2,4,5' für Boden, andere Vegetation und Palmen.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="120"/>
        <source>A {what} of {nx} x {ny} cells at {cell:g} m would need {gib:.1f} GiB, more than the {budget_gib:.1f} GiB allowed. Use a coarser cell size or split the cloud into tiles.</source>
        <translation>Ein Raster ({what}) von {nx} x {ny} Zellen zu {cell:g} m bräuchte {gib:.1f} GiB, mehr als die erlaubten {budget_gib:.1f} GiB. Verwenden Sie eine gröbere Zellengröße oder teilen Sie die Punktwolke in Kacheln.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="121"/>
        <source>Cancelled by the user.</source>
        <translation>Vom Benutzer abgebrochen.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="113"/>
        <source>The terrain model {path} does not cover the point cloud. Check that both are in the same CRS and area.</source>
        <translation>Das Geländemodell {path} deckt die Punktwolke nicht ab. Prüfen Sie, ob beide im selben KBS und Gebiet liegen.</translation>
    </message>
</context>
<context>
    <name>GroveModels</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="124"/>
        <source>Voxel filter and classify (model)</source>
        <translation>Voxelfilter und Klassifikation (Modell)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="125"/>
        <source>The palm paper&apos;s preparation of a cloud as a graphical model, to open and adapt in the modeler: Voxel-grid subsampling (one real point per voxel, 0.1 m) -&gt; Classify points by multi-scale dimensionality with a model from &apos;Train multi-scale point classifier&apos;, removing ground clusters smaller than 0.5 m. The thinned cloud goes to a temporary file; the output is the classified, thinned cloud with the Confidence dimension.</source>
        <translation>Die Aufbereitung einer Punktwolke aus dem Palmen-Artikel als grafisches Modell, zum Öffnen und Anpassen im Modellierer: Voxelraster-Ausdünnung (ein echter Punkt je Voxel, 0.1 m) -&gt; Punkte nach Multiskalen-Dimensionalität klassifizieren, mit einem Modell aus 'Multiskalen-Punktklassifikator trainieren'; Bodencluster kleiner als 0.5 m werden entfernt. Die ausgedünnte Wolke kommt in eine temporäre Datei; die Ausgabe ist die klassifizierte, ausgedünnte Wolke mit der Dimension Confidence.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="126"/>
        <source>Point cloud (.las/.laz).</source>
        <translation>Punktwolke (.las/.laz).</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="127"/>
        <source>Ground clusters smaller than this (m) are reassigned; 0 = off.</source>
        <translation>Bodencluster kleiner als dieser Wert (m) werden umklassifiziert; 0 = aus.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="128"/>
        <source>Model file (.json) from grove:trainmultiscale.</source>
        <translation>Modelldatei (.json) aus grove:trainmultiscale.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="129"/>
        <source>Cell (m) over which the class probabilities are averaged before the class is chosen; 0 = off. 1.0 as in grove:classifymultiscale.</source>
        <translation>Zelle (m), über die die Klassenwahrscheinlichkeiten gemittelt werden, bevor die Klasse gewählt wird; 0 = aus. 1.0 wie in grove:classifymultiscale.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="130"/>
        <source>Voxel edge (m); 0.1 as in the paper. Use the size the training clouds were thinned with.</source>
        <translation>Voxelkante (m); 0.1 wie im Artikel. Verwenden Sie die Größe, mit der die Trainingswolken ausgedünnt wurden.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="131"/>
        <source>Classified point cloud</source>
        <translation>Klassifizierte Punktwolke</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="132"/>
        <source>Input point cloud</source>
        <translation>Eingabe-Punktwolke</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="133"/>
        <source>Minimum ground cluster extent (m)</source>
        <translation>Minimale Ausdehnung eines Bodenclusters (m)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="134"/>
        <source>Model file (.json)</source>
        <translation>Modelldatei (.json)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="135"/>
        <source>Smoothing cell (m, 0 = off)</source>
        <translation>Glättungszelle (m, 0 = aus)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="136"/>
        <source>Voxel size (m)</source>
        <translation>Voxelgröße (m)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="137"/>
        <source>Orchard map and evaluation (model)</source>
        <translation>Obstanlagenkarte und Bewertung (Modell)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="138"/>
        <source>Makes the orchard map of a UAV point cloud (grove:orchardmap: two cloth simulations and the 5 cm Beta-posterior occupancy grid) and evaluates it against your labelled driveable and obstacle polygons (grove:thresholdevaluation): the threshold chosen by the criterion, precision, recall, F1 and ROC AUC in a self-contained HTML report, and optionally the thresholded obstacle map. Label clear areas only and leave the edges of bushes out. Open the model in the modeler to change the map&apos;s other parameters; they are set to the defaults of grove:orchardmap.</source>
        <translation>Erstellt die Obstanlagenkarte einer UAV-Punktwolke (grove:orchardmap: zwei Tuchsimulationen und das 5-cm-Belegungsraster aus der Beta-Posteriori) und bewertet sie an Ihren markierten befahrbaren und Hindernis-Polygonen (grove:thresholdevaluation): der nach dem Kriterium gewählte Schwellenwert, Präzision, Trefferquote, F1 und ROC-AUC in einem eigenständigen HTML-Bericht und wahlweise die Hinderniskarte nach dem Schwellenwert. Markieren Sie nur eindeutige Flächen und lassen Sie die Ränder der Büsche aus. Öffnen Sie das Modell im Modellierer, um die übrigen Parameter der Karte zu ändern; sie stehen auf den Vorgaben von grove:orchardmap.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="139"/>
        <source>Cell size (m)</source>
        <translation>Zellgröße (m)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="140"/>
        <source>Scene (both cloth passes)</source>
        <translation>Szene (beide Tuchdurchgänge)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="141"/>
        <source>Steep slope</source>
        <translation>Steiler Hang</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="142"/>
        <source>Relief</source>
        <translation>Relief</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="143"/>
        <source>Flat</source>
        <translation>Flach</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="144"/>
        <source>Criterion for choosing the threshold</source>
        <translation>Kriterium für die Wahl des Schwellenwerts</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="145"/>
        <source>Maximum F1</source>
        <translation>Maximales F1</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="146"/>
        <source>Youden&apos;s J (recall - false-positive rate)</source>
        <translation>Youden-J (Trefferquote - Falsch-Positiv-Rate)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="147"/>
        <source>Precision = recall (break-even)</source>
        <translation>Präzision = Trefferquote (Break-even)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="148"/>
        <source>Fine classification threshold (m)</source>
        <translation>Feiner Klassifikationsschwellenwert (m)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="149"/>
        <source>UAV point cloud</source>
        <translation>UAV-Punktwolke</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="150"/>
        <source>Labelled areas (polygons)</source>
        <translation>Markierte Flächen (Polygone)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="151"/>
        <source>Label field</source>
        <translation>Klassenfeld</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="152"/>
        <source>Obstacle values (comma list)</source>
        <translation>Hinderniswerte (kommagetrennte Liste)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="153"/>
        <source>Threshold (empty: chosen by the criterion)</source>
        <translation>Schwellenwert (leer: nach dem Kriterium gewählt)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="154"/>
        <source>Evaluation report</source>
        <translation>Bewertungsbericht</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="155"/>
        <source>Obstacle map (thresholded)</source>
        <translation>Hinderniskarte (nach Schwellenwert)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="156"/>
        <source>Sweep table</source>
        <translation>Schwellenwerttabelle</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="157"/>
        <source>Occupancy map</source>
        <translation>Belegungskarte</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="158"/>
        <source>Orchard map (model)</source>
        <translation>Obstanlagenkarte (Modell)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="159"/>
        <source>The orchard-map recipe of &apos;Deriving precise orchard maps for unmanned ground vehicles from UAV images&apos; as a graphical model: a coarse cloth simulation (grove:csfground, 2.0 m cloth), a height filter keeping the points between -0.2 m and 6 m above the coarse cloth (grove:heightfilter), a fine cloth simulation of the kept points (0.5 m cloth, 0.2 m threshold) and the 5 cm Beta-posterior occupancy grid (grove:occupancygrid). Open it in the modeler to change or extend the chain. The one-step algorithm grove:orchardmap computes the same map faster, without writing the intermediate clouds.</source>
        <translation>Das Rezept der Obstanlagenkarte aus 'Deriving precise orchard maps for unmanned ground vehicles from UAV images' als grafisches Modell: eine grobe Tuchsimulation (grove:csfground, 2.0-m-Tuch), ein Höhenfilter, der die Punkte zwischen -0.2 m und 6 m über dem groben Tuch behält (grove:heightfilter), eine feine Tuchsimulation der behaltenen Punkte (0.5-m-Tuch, 0.2 m Schwellenwert) und das 5-cm-Belegungsraster aus der Beta-Posteriori (grove:occupancygrid). Öffnen Sie es im Modellierer, um die Kette zu ändern oder zu erweitern. Der Ein-Schritt-Algorithmus grove:orchardmap berechnet dieselbe Karte schneller, ohne die Zwischenwolken zu schreiben.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="160"/>
        <source>Tolerance below the coarse cloth (m)</source>
        <translation>Toleranz unter dem groben Tuch (m)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="161"/>
        <source>Coarse cloth resolution (m)</source>
        <translation>Auflösung des groben Tuchs (m)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="162"/>
        <source>Scene (both passes)</source>
        <translation>Szene (beide Durchgänge)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="163"/>
        <source>Fine cloth resolution (m)</source>
        <translation>Auflösung des feinen Tuchs (m)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="164"/>
        <source>Maximum height above ground (m)</source>
        <translation>Maximale Höhe über Grund (m)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="165"/>
        <source>Prior</source>
        <translation>Priori</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="166"/>
        <source>Data-driven (from the cloud)</source>
        <translation>Datengetrieben (aus der Wolke)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="167"/>
        <source>Uniform Beta(1, 1)</source>
        <translation>Gleichverteilt Beta(1, 1)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="168"/>
        <source>Counts (n, k, posterior std)</source>
        <translation>Zählungen (n, k, Posteriori-Standardabweichung)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="169"/>
        <source>ROS map (map_server YAML)</source>
        <translation>ROS-Karte (map_server-YAML)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="170"/>
        <source>Palm inventory (model)</source>
        <translation>Palmeninventur (Modell)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="172"/>
        <source>Canopy height above the terrain (GeoTIFF, 0.25 m cells).</source>
        <translation>Kronenhöhe über dem Gelände (GeoTIFF, 0.25-m-Zellen).</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="173"/>
        <source>Crown outlines (polygons) with the same attributes.</source>
        <translation>Kronenumrisse (Polygone) mit denselben Attributen.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="174"/>
        <source>Palm tops (points) with tree_id, height (m), crown_area (m²), crown_diameter (m) and rays_corrected.</source>
        <translation>Palmenspitzen (Punkte) mit tree_id, height (m), crown_area (m²), crown_diameter (m) und rays_corrected.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="175"/>
        <source>UAV point cloud (.las/.laz) in a projected CRS (metres).</source>
        <translation>UAV-Punktwolke (.las/.laz) in einem projizierten KBS (Meter).</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="176"/>
        <source>Lowest tree top and crown cell (m).</source>
        <translation>Niedrigste Baumspitze und Kronenzelle (m).</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="178"/>
        <source>Voxel edge (m, default 0.1 as in the paper): the cloud is first thinned to one real point per voxel (Voxel-grid subsampling), for an even density and faster steps. It must be positive; the thinned cloud goes to a temporary file.</source>
        <translation>Voxelkante (m, Vorgabe 0.1 wie im Artikel): die Wolke wird zuerst auf einen echten Punkt je Voxel ausgedünnt (Voxelraster-Ausdünnung), für eine gleichmäßige Dichte und schnellere Schritte. Sie muss positiv sein; die ausgedünnte Wolke kommt in eine temporäre Datei.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="179"/>
        <source>Canopy height model</source>
        <translation>Kronenhöhenmodell</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="180"/>
        <source>Crowns</source>
        <translation>Kronen</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="181"/>
        <source>Palms</source>
        <translation>Palmen</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="182"/>
        <source>Minimum tree height (m)</source>
        <translation>Minimale Baumhöhe (m)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="184"/>
        <source>Palm inventory with a trained classifier (model)</source>
        <translation>Palmeninventur mit trainiertem Klassifikator (Modell)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="186"/>
        <source>The multi-scale classifier (.json, a random forest also needs its .npz beside it) from &apos;Train multi-scale point classifier&apos; (grove:trainmultiscale), trained with Grove&apos;s codes: ground 2 and palm 5 (other classes, e.g. 3 low and 4 other vegetation, are left out of the canopy). Train it on clouds thinned with the same voxel size.</source>
        <translation>Der Multiskalen-Klassifikator (.json; ein Random Forest braucht auch seine .npz daneben) aus 'Multiskalen-Punktklassifikator trainieren' (grove:trainmultiscale), trainiert mit Groves Codes: Boden 2 und Palme 5 (andere Klassen, z. B. 3 niedrige und 4 andere Vegetation, bleiben aus der Krone heraus). Trainieren Sie ihn auf Wolken, die mit derselben Voxelgröße ausgedünnt wurden.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="187"/>
        <source>Trained point classifier (.json)</source>
        <translation>Trainierter Punktklassifikator (.json)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="171"/>
        <source>The palm inventory as a graphical model, to open and adapt in the modeler: Voxel-grid subsampling (0.1 m, as in the paper) -&gt; Classify ground (cloth simulation, 2 m, class threshold 0.3 m) -&gt; Canopy height model (0.25 m, TIN) -&gt; Detect trees by pouring with the palm values of &apos;Palm inventory from a UAV point cloud&apos; (smoothing and windows scaled to the crown spacing estimated from the canopy height model, round-union merging, blob markers; the positions on the canopy height model, not on canopy plus terrain as in the algorithm). Unlike &apos;Palm inventory from a UAV point cloud&apos; it always reclassifies the ground and writes the thinned and the classified cloud to temporary files. With a trained point classifier use &apos;Palm inventory with a trained classifier (model)&apos;.</source>
        <translation>Die Palmeninventur als grafisches Modell, zum Öffnen und Anpassen im Modellierer: Voxelraster-Ausdünnung (0.1 m, wie in der Studie) -&gt; Boden klassifizieren (Tuchsimulation, 2 m, Klassifizierungsschwellenwert 0.3 m) -&gt; Kronenhöhenmodell (0.25 m, TIN) -&gt; Bäume per Pouring erkennen mit den Palmenwerten von 'Palmeninventur aus einer UAV-Punktwolke' (Glättung und Fenster an den aus dem Kronenhöhenmodell geschätzten Kronenabstand angepasst, Zusammenführung zu runden Kronen, Blob-Marker; die Positionen auf dem Kronenhöhenmodell, nicht wie im Algorithmus auf Kronenhöhe plus Gelände). Anders als 'Palmeninventur aus einer UAV-Punktwolke' klassifiziert es den Boden immer neu und schreibt die ausgedünnte und die klassifizierte Punktwolke in temporäre Dateien. Mit einem trainierten Punktklassifikator verwenden Sie 'Palmeninventur mit trainiertem Klassifikator (Modell)'.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="185"/>
        <source>The palm inventory with a trained point classifier as a graphical model, to open and adapt in the modeler; the steps of &apos;Palm inventory from a UAV point cloud&apos; with a Model: Voxel-grid subsampling (0.1 m, as in the paper) -&gt; Classify points by multi-scale dimensionality (every point becomes ground 2, low vegetation 3, other vegetation 4 or palm 5; ground clusters smaller than 0.5 m are handed to the next best class) -&gt; Canopy height model (0.25 m, TIN) with the classified ground (class 2) as terrain and only the palm class (5) as surface, so undergrowth and broadleaf trees stay at height 0 -&gt; Detect trees by pouring with the palm values of &apos;Palm inventory from a UAV point cloud&apos; (smoothing and windows scaled to the crown spacing estimated from the canopy height model, round-union merging, blob markers). The thinned and the classified clouds go to temporary files. Unlike the algorithm, the model does not drop &apos;ground&apos; points lying more than 1.5 m above the lowest ground nearby (misclassified crown points), so a poor classifier can lift the terrain locally: check the classified cloud with &apos;Voxel filter and classify (model)&apos; when heights look too low.</source>
        <translation>Die Palmeninventur mit einem trainierten Punktklassifikator als grafisches Modell, zum Öffnen und Anpassen im Modellierer; die Schritte von 'Palmeninventur aus einer UAV-Punktwolke' mit einem Modell: Voxelraster-Ausdünnung (0.1 m, wie in der Studie) -&gt; Punkte nach Multiskalen-Dimensionalität klassifizieren (jeder Punkt wird Boden 2, niedrige Vegetation 3, andere Vegetation 4 oder Palme 5; Bodencluster kleiner als 0.5 m gehen an die nächstbeste Klasse) -&gt; Kronenhöhenmodell (0.25 m, TIN) mit dem klassifizierten Boden (Klasse 2) als Gelände und nur der Palmenklasse (5) als Oberfläche, sodass Unterwuchs und Laubbäume auf Höhe 0 bleiben -&gt; Bäume per Pouring erkennen mit den Palmenwerten von 'Palmeninventur aus einer UAV-Punktwolke' (Glättung und Fenster an den aus dem Kronenhöhenmodell geschätzten Kronenabstand angepasst, Zusammenführung zu runden Kronen, Blob-Marker). Die ausgedünnte und die klassifizierte Punktwolke kommen in temporäre Dateien. Anders als der Algorithmus verwirft das Modell keine 'Boden'-Punkte, die mehr als 1.5 m über dem niedrigsten Boden in der Nähe liegen (falsch klassifizierte Kronenpunkte), sodass ein schwacher Klassifikator das Gelände örtlich anheben kann: Prüfen Sie die klassifizierte Punktwolke mit 'Voxelfilter und Klassifikation (Modell)', wenn die Höhen zu niedrig erscheinen.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="177"/>
        <source>Gaussian window in metres (sigma = window / 6); 0 (default) = automatic, sigma = 0.12 times the crown spacing estimated from the canopy height model, as in &apos;Palm inventory from a UAV point cloud&apos;; 5 m (20 px at 0.25 m) was the paper&apos;s palm setting.</source>
        <translation>Gauß-Fenster in Metern (Sigma = Fenster / 6); 0 (Standard) = automatisch, Sigma = 0.12 mal der aus dem Kronenhöhenmodell geschätzte Kronenabstand, wie in 'Palmeninventur aus einer UAV-Punktwolke'; 5 m (20 px bei 0.25 m) war die Palmeneinstellung der Studie.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="183"/>
        <source>Gaussian smoothing window (m; 0 = automatic)</source>
        <translation>Gauß-Glättungsfenster (m; 0 = automatisch)</translation>
    </message>
</context>
<context>
    <name>GrovePlugin</name>
    <message>
        <location filename="../plugin.py" line="124"/>
        <source>Install Grove models into my profile</source>
        <translation>Grove-Modelle in mein Profil installieren</translation>
    </message>
    <message>
        <location filename="../plugin.py" line="127"/>
        <source>Copy Grove&apos;s graphical models into your Processing models folder, where you can open, edit and save them (Models in the toolbox, right-click, Edit Model...).</source>
        <translation>Kopiert Groves grafische Modelle in Ihren Processing-Modellordner, wo Sie sie öffnen, bearbeiten und speichern können (Modelle in der Werkzeugkiste, Rechtsklick, Modell bearbeiten...).</translation>
    </message>
    <message>
        <location filename="../plugin.py" line="139"/>
        <source>The models could not be copied: {0}</source>
        <translation>Die Modelle konnten nicht kopiert werden: {0}</translation>
    </message>
    <message>
        <location filename="../plugin.py" line="142"/>
        <source>{0} Grove model(s) are in {1}. They are listed under Models in the Processing toolbox: right-click one, Edit Model..., or open it in the Graphical Modeler (Model, Open Model...).</source>
        <translation>{0} Grove-Modell(e) liegen in {1}. Sie stehen unter Modelle in der Processing-Werkzeugkiste: Rechtsklick auf eines, Modell bearbeiten..., oder im grafischen Modellierer öffnen (Modell, Modell öffnen...).</translation>
    </message>
    <message>
        <location filename="../plugin.py" line="147"/>
        <source>Kept your own changed copies of: {0} (rename or delete them to install the shipped version).</source>
        <translation>Ihre eigenen geänderten Kopien wurden behalten: {0} (benennen Sie sie um oder löschen Sie sie, um die mitgelieferte Fassung zu installieren).</translation>
    </message>
</context>
<context>
    <name>GroveProvider</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="190"/>
        <source>Ground</source>
        <translation>Boden</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="191"/>
        <source>Orchard maps</source>
        <translation>Obstanlagenkarten</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="192"/>
        <source>Trees</source>
        <translation>Bäume</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="193"/>
        <source>Classification</source>
        <translation>Klassifizierung</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="194"/>
        <source>Evaluation</source>
        <translation>Bewertung</translation>
    </message>
    <message>
        <location filename="../provider.py" line="121"/>
        <source>Grove: UAV point clouds to orchard and plantation maps</source>
        <translation>Grove: Von UAV-Punktwolken zu Karten von Obstanlagen und Plantagen</translation>
    </message>
    <message>
        <location filename="../provider.py" line="139"/>
        <source>Grove: the algorithm module &apos;{0}&apos; could not be loaded: {1}</source>
        <translation>Grove: Das Algorithmusmodul '{0}' konnte nicht geladen werden: {1}</translation>
    </message>
    <message>
        <location filename="../provider.py" line="147"/>
        <source>Grove: the model &apos;{0}&apos; could not be read.</source>
        <translation>Grove: Das Modell '{0}' konnte nicht gelesen werden.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="195"/>
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="196"/>
        <source>Large areas</source>
        <translation>Große Gebiete</translation>
    </message>
</context>
<context>
    <name>HeightFilterAlgorithm</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="199"/>
        <source>Filter points by height above ground</source>
        <translation>Punkte nach Höhe über Grund filtern</translation>
    </message>
    <message>
        <location filename="../algorithms/height_filter.py" line="32"/>
        <source>Input point cloud (with HeightAboveGround)</source>
        <translation>Eingabe-Punktwolke (mit HeightAboveGround)</translation>
    </message>
    <message>
        <location filename="../algorithms/height_filter.py" line="33"/>
        <source>Minimum height above ground (m)</source>
        <translation>Minimale Höhe über Grund (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/height_filter.py" line="36"/>
        <source>Maximum height above ground (m)</source>
        <translation>Maximale Höhe über Grund (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/height_filter.py" line="46"/>
        <source>Points outside the bounds</source>
        <translation>Punkte außerhalb der Grenzen</translation>
    </message>
    <message>
        <location filename="../algorithms/height_filter.py" line="39"/>
        <source>Remove them</source>
        <translation>Entfernen</translation>
    </message>
    <message>
        <location filename="../algorithms/height_filter.py" line="39"/>
        <source>Keep them, classified as noise (7 below, 18 above)</source>
        <translation>Behalten, als Rauschen klassifiziert (7 darunter, 18 darüber)</translation>
    </message>
    <message>
        <location filename="../algorithms/height_filter.py" line="44"/>
        <source>Filtered point cloud</source>
        <translation>Gefilterte Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/height_filter.py" line="45"/>
        <source>Points kept</source>
        <translation>Behaltene Punkte</translation>
    </message>
    <message>
        <location filename="../algorithms/height_filter.py" line="63"/>
        <source>{0} points between {1} m and {2} m; {3} below, {4} above.</source>
        <translation>{0} Punkte zwischen {1} m und {2} m; {3} darunter, {4} darüber.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="200"/>
        <source>&lt;p&gt;Keeps the points whose height above ground lies between a minimum and a maximum, using the &lt;b&gt;HeightAboveGround&lt;/b&gt; dimension written by &lt;i&gt;Classify ground (cloth simulation)&lt;/i&gt; (grove:csfground). In the orchard-map method it runs between a coarse and a fine cloth simulation: it drops points more than 0.2 m below the coarse cloth (low outliers, reconstruction errors) and points higher than the ground robot (6 m), which cannot obstruct it, so that the fine cloth is not pulled up by tree crowns or down by holes.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Input point cloud&lt;/dt&gt;&lt;dd&gt;A .las/.laz cloud with the extra dimension HeightAboveGround (signed, m). Run grove:csfground first if it has none.&lt;/dd&gt;&lt;dt&gt;Minimum height above ground (m, default -0.2)&lt;/dt&gt;&lt;dd&gt;Points lower than this above the cloth are outside. Negative values allow for noise and terrain the cloth bridges; use -0.1 for precise lidar, -0.3 to -0.5 for noisy photogrammetry.&lt;/dd&gt;&lt;dt&gt;Maximum height above ground (m, default 6.0)&lt;/dt&gt;&lt;dd&gt;Points higher than this are outside: the height of the robot plus a margin, or the top of what matters for the map.&lt;/dd&gt;&lt;dt&gt;Action (default: remove)&lt;/dt&gt;&lt;dd&gt;&lt;i&gt;Remove&lt;/i&gt; writes only the points inside the bounds. &lt;i&gt;Keep and classify as noise&lt;/i&gt; writes every point and sets the class of the points outside to 7 (low noise) below the minimum and 18 (high noise) above the maximum; Grove&apos;s algorithms then ignore them.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;p&gt;The filtered point cloud: every attribute, VLR and the CRS of the written points is unchanged (only the classification of the points outside changes with &lt;i&gt;classify&lt;/i&gt;). &lt;b&gt;KEPT_COUNT&lt;/b&gt; is the number of points inside the bounds, &lt;b&gt;REMOVED_COUNT&lt;/b&gt; the number outside (removed, or flagged as noise). Points whose height is not a number (NaN) are kept.&lt;/p&gt;&lt;p&gt;Reference: Deriving precise orchard maps for unmanned ground vehicles from UAV images (two-pass CSF with a height filter); the heights come from the cloth simulation of Zhang, W. et al. (2016), Remote Sensing 8(6), 501.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Behält die Punkte, deren Höhe über Grund zwischen einem Minimum und einem Maximum liegt, anhand der Dimension &lt;b&gt;HeightAboveGround&lt;/b&gt;, die &lt;i&gt;Boden klassifizieren (Tuchsimulation)&lt;/i&gt; (grove:csfground) schreibt. Im Verfahren der Obstanlagenkarte läuft es zwischen einer groben und einer feinen Tuchsimulation: Es verwirft Punkte, die mehr als 0.2 m unter dem groben Tuch liegen (niedrige Ausreißer, Rekonstruktionsfehler), und Punkte, die höher als der Bodenroboter (6 m) liegen und ihn daher nicht behindern können, damit das feine Tuch weder von Baumkronen nach oben noch von Löchern nach unten gezogen wird.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Eingabe-Punktwolke&lt;/dt&gt;&lt;dd&gt;Eine .las/.laz-Punktwolke mit der Zusatzdimension HeightAboveGround (vorzeichenbehaftet, m). Führen Sie zuerst grove:csfground aus, wenn sie keine hat.&lt;/dd&gt;&lt;dt&gt;Minimale Höhe über Grund (m, Standard -0.2)&lt;/dt&gt;&lt;dd&gt;Punkte, die weniger als diesen Wert über dem Tuch liegen, sind außerhalb. Negative Werte berücksichtigen Rauschen und Gelände, das das Tuch überbrückt; verwenden Sie -0.1 für präzises Lidar, -0.3 bis -0.5 für verrauschte Photogrammetrie.&lt;/dd&gt;&lt;dt&gt;Maximale Höhe über Grund (m, Standard 6.0)&lt;/dt&gt;&lt;dd&gt;Höhere Punkte sind außerhalb: die Höhe des Roboters plus ein Puffer oder die Oberkante dessen, was für die Karte von Bedeutung ist.&lt;/dd&gt;&lt;dt&gt;Aktion (Standard: entfernen)&lt;/dt&gt;&lt;dd&gt;&lt;i&gt;Entfernen&lt;/i&gt; schreibt nur die Punkte innerhalb der Grenzen. &lt;i&gt;Behalten und als Rauschen klassifizieren&lt;/i&gt; schreibt jeden Punkt und setzt die Klasse der Punkte außerhalb unterhalb des Minimums auf 7 (niedriges Rauschen) und oberhalb des Maximums auf 18 (hohes Rauschen); die Algorithmen von Grove ignorieren sie dann.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;p&gt;Die gefilterte Punktwolke: Alle Attribute, VLR und das KBS der geschriebenen Punkte bleiben unverändert (nur die Klassifizierung der Punkte außerhalb ändert sich mit &lt;i&gt;klassifizieren&lt;/i&gt;). &lt;b&gt;KEPT_COUNT&lt;/b&gt; ist die Anzahl der Punkte innerhalb der Grenzen, &lt;b&gt;REMOVED_COUNT&lt;/b&gt; die Anzahl außerhalb (entfernt oder als Rauschen markiert). Punkte, deren Höhe keine Zahl ist (NaN), werden behalten.&lt;/p&gt;&lt;p&gt;Literatur: Deriving precise orchard maps for unmanned ground vehicles from UAV images (zweistufiger CSF mit einem Höhenfilter); die Höhen stammen aus der Tuchsimulation von Zhang, W. et al. (2016), Remote Sensing 8(6), 501.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>OccupancyGridAlgorithm</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="203"/>
        <source>Occupancy grid map (Beta posterior)</source>
        <translation>Belegungskarte (Occupancy Grid, Beta-Posterior)</translation>
    </message>
    <message>
        <location filename="../algorithms/occupancy_grid.py" line="36"/>
        <source>Classified point cloud</source>
        <translation>Klassifizierte Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/occupancy_grid.py" line="37"/>
        <source>Cell size (m)</source>
        <translation>Zellengröße (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/occupancy_grid.py" line="39"/>
        <source>Ground classes</source>
        <translation>Bodenklassen</translation>
    </message>
    <message>
        <location filename="../algorithms/occupancy_grid.py" line="41"/>
        <source>Ignored classes</source>
        <translation>Ignorierte Klassen</translation>
    </message>
    <message>
        <location filename="../algorithms/occupancy_grid.py" line="51"/>
        <source>ground classes</source>
        <translation>Bodenklassen</translation>
    </message>
    <message>
        <location filename="../algorithms/occupancy_grid.py" line="52"/>
        <source>ignored classes</source>
        <translation>Ignorierte Klassen</translation>
    </message>
    <message>
        <location filename="../algorithms/occupancy_grid.py" line="56"/>
        <source>No ground class was given. Set Ground classes to the code(s) of ground, usually 2.</source>
        <translation>Es wurde keine Bodenklasse angegeben. Setzen Sie Bodenklassen auf den/die Code(s) für Boden, meist 2.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="204"/>
        <source>&lt;p&gt;Turns a cloud classified into ground and off-ground points into a probabilistic occupancy grid for ground robots: a float32 GeoTIFF whose cells hold the probability (0 = driveable, 1 = obstacle) that the cell is occupied, styled white to black with unknown cells amber. The counts are accumulated chunk by chunk while the file is read, so memory is that of the grid, not of the cloud (100 million points and more work).&lt;/p&gt;&lt;p&gt;&lt;b&gt;The posterior.&lt;/b&gt; Each cell with &lt;i&gt;n&lt;/i&gt; points of which &lt;i&gt;k&lt;/i&gt; are off-ground gets the posterior mean E = (&amp;alpha; + k) / (&amp;alpha; + &amp;beta; + n) of a Beta(&amp;alpha;, &amp;beta;) prior updated by its points. Cells without points are &lt;i&gt;unknown&lt;/i&gt; (nodata), never 0 or 1.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Data-driven prior&lt;/b&gt; (Grove&apos;s reading of the method&apos;s &quot;the prior reflects the binomial distribution of the average points per cell in the categories off-ground and ground, weighted by the inverse average surface densities of the respective partial clouds&quot;): over the C observed cells, an average cell holds N&lt;sub&gt;o&lt;/sub&gt;/C off-ground and N&lt;sub&gt;g&lt;/sub&gt;/C ground points; the off-ground and ground clouds have average densities N&lt;sub&gt;o&lt;/sub&gt;/C&lt;sub&gt;o&lt;/sub&gt; and N&lt;sub&gt;g&lt;/sub&gt;/C&lt;sub&gt;g&lt;/sub&gt; points per cell of their own footprints (C&lt;sub&gt;o&lt;/sub&gt;, C&lt;sub&gt;g&lt;/sub&gt;: cells holding at least one off-ground, resp. ground point). Dividing gives &amp;alpha; = C&lt;sub&gt;o&lt;/sub&gt;/C and &amp;beta; = C&lt;sub&gt;g&lt;/sub&gt;/C. The prior mean C&lt;sub&gt;o&lt;/sub&gt;/(C&lt;sub&gt;o&lt;/sub&gt;+C&lt;sub&gt;g&lt;/sub&gt;) is the share of the area the obstacles cover, whatever the sampling density of each surface, and the prior weighs between one and two points.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Damping.&lt;/b&gt; E = w&amp;middot;k/n + (1&amp;minus;w)&amp;middot;&amp;alpha;/(&amp;alpha;+&amp;beta;) with w = n/(n+&amp;alpha;+&amp;beta;): a cell seen by one or two points stays close to the prior mean (one stray point cannot make it certain), a cell with many points is decided by them.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Input point cloud&lt;/dt&gt;&lt;dd&gt;A classified .las/.laz cloud, for example the output of grove:csfground.&lt;/dd&gt;&lt;dt&gt;Cell size (m, default 0.05)&lt;/dt&gt;&lt;dd&gt;The method uses 5 cm. Use cells holding a few points at least: about 5-10 points per cell for dense UAV photogrammetry (2000 points/m&amp;sup2; at 5 cm gives 5). Larger cells for sparse clouds. The grid&apos;s origin is snapped to multiples of the cell size so that maps of different flights and tiles align cell for cell.&lt;/dd&gt;&lt;dt&gt;Ground classes (default &quot;2&quot;)&lt;/dt&gt;&lt;dd&gt;Comma list of the codes that mean ground; every other counted point is off-ground.&lt;/dd&gt;&lt;dt&gt;Ignored classes (default &quot;7,18&quot;)&lt;/dt&gt;&lt;dd&gt;Codes not counted at all (noise). Withheld points are never counted.&lt;/dd&gt;&lt;dt&gt;Prior (default: data-driven)&lt;/dt&gt;&lt;dd&gt;&lt;i&gt;Data-driven&lt;/i&gt; as above; &lt;i&gt;uniform&lt;/i&gt; Beta(1, 1); &lt;i&gt;manual&lt;/i&gt; uses Alpha and Beta.&lt;/dd&gt;&lt;dt&gt;Alpha, Beta (manual prior, default 1)&lt;/dt&gt;&lt;dd&gt;Prior pseudo-counts of off-ground and ground points, both greater than 0. Their sum is how many points the prior weighs.&lt;/dd&gt;&lt;dt&gt;ROS free / occupied thresholds (FREE_THRESH, OCCUPIED_THRESH; advanced, defaults 0.196 / 0.65)&lt;/dt&gt;&lt;dd&gt;For the ROS map: cells with E below the free threshold are free (254), above the occupied threshold occupied (0), others and unknown cells 205. The defaults are map_server&apos;s; the free threshold must be lower than the occupied one.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Occupancy&lt;/b&gt;: band 1 = E, nodata (NaN) where no point fell, in the input&apos;s CRS.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Counts&lt;/b&gt; (optional): band 1 = n, band 2 = k, band 3 = the posterior standard deviation &amp;radic;(pq / ((p+q)&amp;sup2;(p+q+1))), p = &amp;alpha;+k, q = &amp;beta;+n&amp;minus;k.&lt;/li&gt;&lt;li&gt;&lt;b&gt;ROS map&lt;/b&gt; (optional .yaml): a map_server map (trinary mode) with a binary PGM of the same name beside it; origin = the lower-left corner, rows north-up as in the GeoTIFF. Load it with nav2&apos;s map_server: &lt;code&gt;ros2 run nav2_map_server map_server --ros-args -p yaml_filename:=map.yaml&lt;/code&gt;.&lt;/li&gt;&lt;li&gt;ALPHA_USED, BETA_USED, COVERAGE (share of the grid&apos;s cells observed) and CELLS (cells in the grid).&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Grids too large for memory (e.g. 10 km at 5 cm) are refused with their size: use a larger cell or tiles. The cell size is in metres and converted when the CRS is measured in feet; geographic CRSs (degrees) are refused. Clouds with fewer than 2 points per observed cell get a warning with a suggested cell size.&lt;/p&gt;&lt;p&gt;Reference: Deriving precise orchard maps for unmanned ground vehicles from UAV images (5 cm Beta-posterior occupancy map; obstacles separated at about E = 0.40 with precision and recall over 0.97); occupancy grids after Elfes, A. (1989), Using occupancy grids for mobile robot perception and navigation, Computer 22(6), 46-57.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Macht aus einer in Boden- und Nicht-Bodenpunkte klassifizierten Punktwolke eine probabilistische Belegungskarte (Occupancy Grid) für Bodenroboter: ein float32-GeoTIFF, dessen Zellen die Wahrscheinlichkeit (0 = befahrbar, 1 = Hindernis) enthalten, dass die Zelle belegt ist, von weiß bis schwarz dargestellt, unbekannte Zellen bernsteinfarben. Die Zählungen werden beim Lesen der Datei Block für Block aufsummiert, sodass der Speicherbedarf der des Rasters ist, nicht der der Punktwolke (100 Millionen Punkte und mehr funktionieren).&lt;/p&gt;&lt;p&gt;&lt;b&gt;Der Posterior.&lt;/b&gt; Jede Zelle mit &lt;i&gt;n&lt;/i&gt; Punkten, von denen &lt;i&gt;k&lt;/i&gt; Nicht-Bodenpunkte sind, erhält den Posterior-Mittelwert E = (&amp;alpha; + k) / (&amp;alpha; + &amp;beta; + n) eines Beta(&amp;alpha;, &amp;beta;)-Priors, der durch ihre Punkte aktualisiert wird. Zellen ohne Punkte sind &lt;i&gt;unbekannt&lt;/i&gt; (NoData), nie 0 oder 1.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Datengetriebener Prior&lt;/b&gt; (Groves Lesart der Formulierung der Methode „the prior reflects the binomial distribution of the average points per cell in the categories off-ground and ground, weighted by the inverse average surface densities of the respective partial clouds“): Über die C beobachteten Zellen enthält eine durchschnittliche Zelle N&lt;sub&gt;o&lt;/sub&gt;/C Nicht-Boden- und N&lt;sub&gt;g&lt;/sub&gt;/C Bodenpunkte; die Nicht-Boden- und die Boden-Punktwolke haben mittlere Dichten von N&lt;sub&gt;o&lt;/sub&gt;/C&lt;sub&gt;o&lt;/sub&gt; und N&lt;sub&gt;g&lt;/sub&gt;/C&lt;sub&gt;g&lt;/sub&gt; Punkten je Zelle ihrer eigenen Abdeckung (C&lt;sub&gt;o&lt;/sub&gt;, C&lt;sub&gt;g&lt;/sub&gt;: Zellen mit mindestens einem Nicht-Boden- bzw. Bodenpunkt). Die Division ergibt &amp;alpha; = C&lt;sub&gt;o&lt;/sub&gt;/C und &amp;beta; = C&lt;sub&gt;g&lt;/sub&gt;/C. Der Prior-Mittelwert C&lt;sub&gt;o&lt;/sub&gt;/(C&lt;sub&gt;o&lt;/sub&gt;+C&lt;sub&gt;g&lt;/sub&gt;) ist der Flächenanteil, den die Hindernisse bedecken, unabhängig von der Abtastdichte jeder Oberfläche, und der Prior wiegt zwischen einem und zwei Punkten.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Dämpfung.&lt;/b&gt; E = w&amp;middot;k/n + (1&amp;minus;w)&amp;middot;&amp;alpha;/(&amp;alpha;+&amp;beta;) mit w = n/(n+&amp;alpha;+&amp;beta;): Eine Zelle, die nur ein oder zwei Punkte erfasst haben, bleibt nahe am Prior-Mittelwert (ein einzelner verirrter Punkt kann sie nicht sicher machen), über eine Zelle mit vielen Punkten entscheiden diese.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Eingabe-Punktwolke&lt;/dt&gt;&lt;dd&gt;Eine klassifizierte .las/.laz-Punktwolke, zum Beispiel die Ausgabe von grove:csfground.&lt;/dd&gt;&lt;dt&gt;Zellengröße (m, Standard 0.05)&lt;/dt&gt;&lt;dd&gt;Die Methode verwendet 5 cm. Verwenden Sie Zellen, die mindestens einige Punkte enthalten: etwa 5-10 Punkte je Zelle bei dichter UAV-Photogrammetrie (2000 Punkte/m&amp;sup2; ergeben bei 5 cm 5). Größere Zellen für dünne Punktwolken. Der Ursprung des Rasters wird auf Vielfache der Zellengröße ausgerichtet, sodass Karten verschiedener Befliegungen und Kacheln Zelle für Zelle übereinstimmen.&lt;/dd&gt;&lt;dt&gt;Bodenklassen (Standard &quot;2&quot;)&lt;/dt&gt;&lt;dd&gt;Kommagetrennte Liste der Codes, die Boden bedeuten; jeder andere gezählte Punkt ist Nicht-Boden.&lt;/dd&gt;&lt;dt&gt;Ignorierte Klassen (Standard &quot;7,18&quot;)&lt;/dt&gt;&lt;dd&gt;Codes, die gar nicht gezählt werden (Rauschen). Zurückgehaltene Punkte werden nie gezählt.&lt;/dd&gt;&lt;dt&gt;Prior (Standard: datengetrieben)&lt;/dt&gt;&lt;dd&gt;&lt;i&gt;Datengetrieben&lt;/i&gt; wie oben; &lt;i&gt;gleichverteilt&lt;/i&gt; Beta(1, 1); &lt;i&gt;manuell&lt;/i&gt; verwendet Alpha und Beta.&lt;/dd&gt;&lt;dt&gt;Alpha, Beta (manueller Prior, Standard 1)&lt;/dt&gt;&lt;dd&gt;Prior-Pseudozählungen der Nicht-Boden- und Bodenpunkte, beide größer als 0. Ihre Summe gibt an, wie viele Punkte der Prior wiegt.&lt;/dd&gt;&lt;dt&gt;ROS-Schwellenwerte frei / belegt (FREE_THRESH, OCCUPIED_THRESH; erweitert, Standard 0.196 / 0.65)&lt;/dt&gt;&lt;dd&gt;Für die ROS-Karte: Zellen mit E unter dem Schwellenwert „frei“ sind frei (254), über dem Schwellenwert „belegt“ belegt (0), alle übrigen sowie unbekannte Zellen 205. Die Standardwerte stammen von map_server; der Schwellenwert „frei“ muss niedriger sein als der Schwellenwert „belegt“.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Belegung&lt;/b&gt;: Kanal 1 = E, NoData (NaN), wo kein Punkt gefallen ist, im KBS der Eingabe.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Zählungen&lt;/b&gt; (optional): Kanal 1 = n, Kanal 2 = k, Kanal 3 = die Posterior-Standardabweichung &amp;radic;(pq / ((p+q)&amp;sup2;(p+q+1))), p = &amp;alpha;+k, q = &amp;beta;+n&amp;minus;k.&lt;/li&gt;&lt;li&gt;&lt;b&gt;ROS-Karte&lt;/b&gt; (optional .yaml): eine map_server-Karte (trinary mode) mit einem gleichnamigen binären PGM daneben; Ursprung = die untere linke Ecke, Zeilen nordausgerichtet wie im GeoTIFF. Laden Sie sie mit dem map_server von nav2: &lt;code&gt;ros2 run nav2_map_server map_server --ros-args -p yaml_filename:=map.yaml&lt;/code&gt;.&lt;/li&gt;&lt;li&gt;ALPHA_USED, BETA_USED, COVERAGE (Anteil der beobachteten Rasterzellen) und CELLS (Zellen im Raster).&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Raster, die zu groß für den Arbeitsspeicher sind (z. B. 10 km bei 5 cm), werden unter Angabe ihrer Größe abgelehnt: Verwenden Sie eine größere Zelle oder Kacheln. Die Zellengröße ist in Metern angegeben und wird umgerechnet, wenn das KBS in Fuß gemessen wird; geographische KBS (Grad) werden abgelehnt. Punktwolken mit weniger als 2 Punkten je beobachteter Zelle erhalten eine Warnung mit einer vorgeschlagenen Zellengröße.&lt;/p&gt;&lt;p&gt;Literatur: Deriving precise orchard maps for unmanned ground vehicles from UAV images (Beta-Posterior-Belegungskarte mit 5 cm; Hindernisse bei etwa E = 0.40 getrennt, mit Genauigkeit und Trefferquote über 0.97); Belegungskarten nach Elfes, A. (1989), Using occupancy grids for mobile robot perception and navigation, Computer 22(6), 46-57.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>OrchardMapAlgorithm</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="207"/>
        <source>UAV orchard map (two-pass CSF → occupancy)</source>
        <translation>UAV-Obstanlagenkarte (zweistufiger CSF → Belegung)</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map.py" line="43"/>
        <source>UAV point cloud</source>
        <translation>UAV-Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map.py" line="46"/>
        <source>Classified point cloud</source>
        <translation>Klassifizierte Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map.py" line="47"/>
        <source>Points kept by the height filter</source>
        <translation>Vom Höhenfilter behaltene Punkte</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map.py" line="47"/>
        <source>Points removed by the height filter</source>
        <translation>Vom Höhenfilter entfernte Punkte</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map.py" line="47"/>
        <source>Ground points (fine pass)</source>
        <translation>Bodenpunkte (feiner Durchgang)</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map.py" line="47"/>
        <source>Off-ground points (fine pass)</source>
        <translation>Nicht-Bodenpunkte (feiner Durchgang)</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map.py" line="69"/>
        <source>Coarse and fine cloth simulations, occupancy counts</source>
        <translation>Grobe und feine Tuchsimulation, Belegungszählung</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map.py" line="74"/>
        <source>Height filter: {0} kept, {1} below, {2} above. Fine pass: {3} ground, {4} off-ground. Times: coarse {5:.1f} s, fine {6:.1f} s, grid {7:.1f} s.</source>
        <translation>Höhenfilter: {0} behalten, {1} darunter, {2} darüber. Feiner Durchgang: {3} Boden, {4} Nicht-Boden. Zeiten: grob {5:.1f} s, fein {6:.1f} s, Raster {7:.1f} s.</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map.py" line="90"/>
        <source>Writing {0}</source>
        <translation>Schreibe {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map.py" line="81"/>
        <source>The site&apos;s mean tilt of {0:.1f} % was removed before the cloth simulations.</source>
        <translation>Die mittlere Neigung des Gebiets von {0:.1f} % wurde vor den Tuchsimulationen entfernt.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="208"/>
        <source>&lt;p&gt;Runs the whole recipe of &quot;Deriving precise orchard maps for unmanned ground vehicles from UAV images&quot; on a UAV point cloud, with the paper&apos;s defaults, and writes a georeferenced probabilistic occupancy grid for ground robots:&lt;/p&gt;&lt;ol&gt;&lt;li&gt;a coarse cloth simulation (scene &lt;i&gt;Relief&lt;/i&gt;, 2.0 m cloth) gives every point its height above the ground;&lt;/li&gt;&lt;li&gt;points more than 0.2 m below the cloth (outliers, holes) and above the robot&apos;s height (6 m) are dropped;&lt;/li&gt;&lt;li&gt;a fine cloth simulation (0.5 m cloth, 0.2 m class threshold) of the remaining points separates ground from off-ground (bushes, trunks, tall grass, obstacles);&lt;/li&gt;&lt;li&gt;a 5 cm grid of the posterior mean occupancy under a Beta prior.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;Before the coarse pass, gross low outliers (points more than 5 m below their 10 m neighbourhood, which would pin the cloth down) are removed; they count as removed below. Lengths are in metres and converted when the CRS is in feet.&lt;/p&gt;&lt;p&gt;The cloud is read once; the intermediate clouds stay in memory. With the Grove refinement off and the cloth simulation as the ground under the height band it gives the same map as the graphical model &lt;i&gt;Orchard map (model)&lt;/i&gt;, which chains grove:csfground, grove:heightfilter, grove:csfground and grove:occupancygrid and can be edited in the modeler.&lt;/p&gt;&lt;p&gt;&lt;b&gt;The posterior.&lt;/b&gt; Each cell with &lt;i&gt;n&lt;/i&gt; points of which &lt;i&gt;k&lt;/i&gt; are off-ground gets the posterior mean E = (&amp;alpha; + k) / (&amp;alpha; + &amp;beta; + n) of a Beta(&amp;alpha;, &amp;beta;) prior updated by its points. Cells without points are &lt;i&gt;unknown&lt;/i&gt; (nodata), never 0 or 1.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Data-driven prior&lt;/b&gt; (Grove&apos;s reading of the method&apos;s &quot;the prior reflects the binomial distribution of the average points per cell in the categories off-ground and ground, weighted by the inverse average surface densities of the respective partial clouds&quot;): over the C observed cells, an average cell holds N&lt;sub&gt;o&lt;/sub&gt;/C off-ground and N&lt;sub&gt;g&lt;/sub&gt;/C ground points; the off-ground and ground clouds have average densities N&lt;sub&gt;o&lt;/sub&gt;/C&lt;sub&gt;o&lt;/sub&gt; and N&lt;sub&gt;g&lt;/sub&gt;/C&lt;sub&gt;g&lt;/sub&gt; points per cell of their own footprints (C&lt;sub&gt;o&lt;/sub&gt;, C&lt;sub&gt;g&lt;/sub&gt;: cells holding at least one off-ground, resp. ground point). Dividing gives &amp;alpha; = C&lt;sub&gt;o&lt;/sub&gt;/C and &amp;beta; = C&lt;sub&gt;g&lt;/sub&gt;/C. The prior mean C&lt;sub&gt;o&lt;/sub&gt;/(C&lt;sub&gt;o&lt;/sub&gt;+C&lt;sub&gt;g&lt;/sub&gt;) is the share of the area the obstacles cover, whatever the sampling density of each surface, and the prior weighs between one and two points.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Damping.&lt;/b&gt; E = w&amp;middot;k/n + (1&amp;minus;w)&amp;middot;&amp;alpha;/(&amp;alpha;+&amp;beta;) with w = n/(n+&amp;alpha;+&amp;beta;): a cell seen by one or two points stays close to the prior mean (one stray point cannot make it certain), a cell with many points is decided by them.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;UAV point cloud&lt;/dt&gt;&lt;dd&gt;A .las/.laz cloud in a projected CRS, classified or not: its classes are replaced, except noise (7, 18), which is left out like withheld points.&lt;/dd&gt;&lt;dt&gt;Ground under the height band (GROUND_METHOD; default 1, adaptive)&lt;/dt&gt;&lt;dd&gt;How step 1 finds the ground that the height band is measured from: 1, the adaptive filter of &lt;i&gt;Classify ground (adaptive)&lt;/i&gt; with its defaults, which follows sloped terrain where a 2 m cloth hangs below it (the coarse scene and resolution are then not used); 0, the paper&apos;s coarse cloth. The fine pass is a cloth simulation either way. On the 84 tuning scenes of the orchard family the adaptive ground was never worse than the coarse cloth (by at most 0.0002 in min(precision, recall)) and lifted a 3000 points/m&amp;sup2; slope from 0.91 to 0.99.&lt;/dd&gt;&lt;dt&gt;Coarse scene (default Relief)&lt;/dt&gt;&lt;dd&gt;Cloth rigidness of both passes: Steep slope, Relief or Flat, as in grove:csfground. Flat suits flat orchards, Steep slope terraces.&lt;/dd&gt;&lt;dt&gt;Coarse cloth resolution (m, default 2.0)&lt;/dt&gt;&lt;dd&gt;Larger than the widest bush or crown, so that the coarse cloth does not sag into them.&lt;/dd&gt;&lt;dt&gt;Tolerance below the coarse cloth (m, default 0.2)&lt;/dt&gt;&lt;dd&gt;Points lower than this below the coarse cloth are dropped.&lt;/dd&gt;&lt;dt&gt;Maximum height above ground (m, default 6.0)&lt;/dt&gt;&lt;dd&gt;Points higher than this above the coarse cloth are dropped: the robot drives under them.&lt;/dd&gt;&lt;dt&gt;Fine cloth resolution (m, default 0.5)&lt;/dt&gt;&lt;dd&gt;Follows the terrain between the rows closely.&lt;/dd&gt;&lt;dt&gt;Fine classification threshold (m, default 0.2)&lt;/dt&gt;&lt;dd&gt;Points higher than this above the fine cloth are off-ground: the smallest obstacle height that matters for the robot. Grass taller than this counts as obstacle (with the refinement, only where something within 0.4 m reaches the minimum obstacle height, below).&lt;/dd&gt;&lt;dt&gt;Cell size (m, default 0.05)&lt;/dt&gt;&lt;dd&gt;Map resolution; see grove:occupancygrid.&lt;/dd&gt;&lt;dt&gt;Prior (default: data-driven)&lt;/dt&gt;&lt;dd&gt;As in grove:occupancygrid.&lt;/dd&gt;&lt;dt&gt;Alpha, Beta (advanced, manual prior, default 1)&lt;/dt&gt;&lt;dd&gt;The prior&apos;s pseudo-counts of off-ground and ground points, as in grove:occupancygrid.&lt;/dd&gt;&lt;dt&gt;Grove refinement (advanced, default on)&lt;/dt&gt;&lt;dd&gt;The fine cloth is slope-smoothed (CSF&apos;s post-processing), so that it settles on raised flat surfaces such as patches of tall grass instead of bridging under them, which would turn the grass into an obstacle. Smoothing can also lift the cloth onto gently rounded low bushes, so the same cloth before smoothing keeps a vote: a point is off-ground when it is more than the fine threshold above the smoothed cloth &lt;i&gt;or&lt;/i&gt; 0.5 m or more above the plain one. And a ground point lying the fine threshold (0.2 m) or more below an off-ground point of its own map cell counts as off-ground: it is the foot of a bush wall or lies under a canopy, not driveable ground. The five settings below also belong to the refinement. Off: the paper&apos;s rule, cloths and prior, off-ground when |height above the plain fine cloth| &amp;ge; the fine threshold; with GROUND_METHOD 0 exactly what the graphical model computes. On the orchard family of docs/accuracy.md the paper&apos;s rule falls to min(precision, recall) 0.33 in alleys of tall grass; with the refinement the worst member scores 0.87-0.93.&lt;/dd&gt;&lt;dt&gt;Remove the site&apos;s mean tilt before the cloths (DETREND; with the refinement, advanced, default on)&lt;/dt&gt;&lt;dd&gt;A plane fitted through the low points of every 2 m column is subtracted before both cloth simulations and added back afterwards, so heights above the ground keep their meaning. A cloth dropped onto a 15-25 % slope hangs metres below the uphill part of the cloud and makes the ground there an obstacle; with the tilt removed, such slopes map as well as flat sites (min(P, R) 0.66-0.78 before, 0.97-0.99 after, measured with the fine cloth over the elevations; with FLATTEN, below, the fine cloth meets a flat cloud anyway and the tilt&apos;s removal matters for the ground under the band only). Tilts under 2 % are left alone, so nearly flat sites get exactly the method&apos;s cloths. The log says when a tilt was removed.&lt;/dd&gt;&lt;dt&gt;Fine cloth over the heights above the band&apos;s ground (FLATTEN; with the refinement, advanced, default on)&lt;/dt&gt;&lt;dd&gt;The fine cloth is simulated over the kept points&apos; heights above the ground under the height band instead of their elevations, so it meets a flat cloud whatever the terrain. Over the elevations, on rolling ground the cloth bridges hollows and cuts crests (removing the mean tilt does not help there), and it starts at the lowest kept point, so where the ground lies higher it falls farther and lands harder. On the orchard family&apos;s validation scenes the worst orchard on rolling ground rose from min(P, R) 0.62-0.65 to 0.97-0.99, and the family&apos;s worst case moved by &amp;minus;0.003 to +0.013 (low bushes in tall grass, the hardest member either way); on a hillier copy of the family (8 times the relief) the worst scene rose from 0.47-0.51 to 0.87-0.89. In tiles it also makes every tile&apos;s fine cloth start where one run&apos;s over the whole area does.&lt;/dd&gt;&lt;dt&gt;Neighbourhood prior strength (NEIGHBOURHOOD; points, with the refinement, advanced, default 3, 0 = off)&lt;/dt&gt;&lt;dd&gt;At 600 points/m&amp;sup2; a 5 cm cell holds one or two points and says little by itself: a bush cell whose only point is a ground point seen through the foliage reads as free. With a strength s &amp;gt; 0 each cell&apos;s prior is the posterior of its eight neighbours&apos; pooled counts (m), weighing as s points: E = (s&amp;middot;m + k) / (s + n). Cells without points stay unknown. It raises the worst case of sparse clouds by up to 0.06 and leaves dense ones (8 and more points per cell) practically unchanged. 3 (before: 1) was chosen with the side rule on the orchard family&apos;s tuning scenes; on its validation scenes it lifts the worst case at 600 points/m&amp;sup2; from 0.868 to 0.885. 0 is the method&apos;s per-cell prior.&lt;/dd&gt;&lt;dt&gt;Obstacle sides (SIDE_STEP; m, with the refinement, advanced, default 0.1, 0 = off)&lt;/dt&gt;&lt;dd&gt;The smoothed cloth that settles on tall grass also climbs the rounded sides of low bushes standing in it, so a ring of cells around each such bush reads driveable. A cell beside an obstacle cell (one with at least half of its points off-ground) whose highest point stands this much or more above its own highest point lies on that obstacle&apos;s side: its points 0.15 m or more above the ground, where the smoothed cloth lies 0.3 m or more above the ground (it has climbed onto something), count as off-ground. Bare ground beside a bush, and the foot of tall bushes the cloth does not climb, are left alone. On the orchard family&apos;s validation scenes (docs/accuracy.md) it lifts the worst member, low bushes in tall grass, by 0.018-0.025 in min(precision, recall) at every density (1500 points/m&amp;sup2;: 0.882 to 0.907); at each scene&apos;s best threshold no member&apos;s worst case falls by more than 0.002.&lt;/dd&gt;&lt;dt&gt;Low vegetation: minimum obstacle height (MIN_OBSTACLE_HEIGHT; m, with the refinement, advanced, default 0.55, 0 = off)&lt;/dt&gt;&lt;dd&gt;Grass and weeds are driveable: a point counts as an obstacle only where some point within 0.4 m of its map cell stands this high or more above the ground under the height band. Rough weeds that the fine cloth bridges under, and smooth ones it cuts through, otherwise read as obstacles across whole alleys; a bush, a trunk or a post reaches above this height within 0.4 m of each of its cells, so its rims and see-through parts stay obstacles. Chosen by the worst case on the orchard family&apos;s tuning seeds and on 15 scenes of an independent generator (weeds 0.35-0.8 m tall, bushes from 0.65 m); validated on scenes neither was chosen on: the independent generator&apos;s worst scene rose from min(precision, recall) 0.672 to 0.713 (median 0.940 to 0.947) and no scene of the family fell by more than 0.002 (docs/accuracy.md). Obstacles lower than this everywhere within 0.4 m (stones, low stakes, seedlings) become driveable: set 0 where they matter. Weeds taller than this remain obstacles.&lt;/dd&gt;&lt;dt&gt;ROS free / occupied thresholds (FREE_THRESH, OCCUPIED_THRESH; advanced, defaults 0.196 / 0.65)&lt;/dt&gt;&lt;dd&gt;For the ROS map, as in grove:occupancygrid.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Occupancy map&lt;/b&gt;: float32 GeoTIFF, band 1 = posterior mean E (0 driveable to 1 obstacle), nodata where no point fell, in the input&apos;s CRS, the origin snapped to the cell size; styled white to black.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Classified point cloud&lt;/b&gt; (optional): the points kept by the height filter, classified as in the map (2 ground, 1 off-ground; noise keeps its class), with HeightAboveGround above the (smoothed) fine cloth; every other attribute unchanged.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Counts&lt;/b&gt; (optional): n, k and the posterior standard deviation.&lt;/li&gt;&lt;li&gt;&lt;b&gt;ROS map&lt;/b&gt; (optional): map_server YAML + PGM, as in grove:occupancygrid.&lt;/li&gt;&lt;li&gt;Numbers: KEPT_COUNT, REMOVED_COUNT (height filter), GROUND_COUNT, OFFGROUND_COUNT (fine pass), ALPHA_USED, BETA_USED, COVERAGE, CELLS.&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Caveats: photogrammetry sees no ground under dense bushes; those cells are decided by the bush points above them. Grass and weeds taller than the minimum obstacle height (0.55 m) are obstacles. Bushes of about 1 m or less standing in grass of 0.3 m or more are the hardest case: both cloths rest on the grass, the bush stands only 0.35-0.65 m above them, and parts of it can read as free (the side rule gives back most of their rims, not the grass tops the plain cloth&apos;s vote calls obstacles). The published map separates obstacles from driveable ground at E = 0.4013 with precision and recall above 0.97; check yours with &lt;i&gt;Evaluate map against labelled areas&lt;/i&gt;.&lt;/p&gt;&lt;p&gt;References: Deriving precise orchard maps for unmanned ground vehicles from UAV images (the method and its defaults); Zhang, W. et al. (2016), An easy-to-use airborne LiDAR data filtering method based on cloth simulation, Remote Sensing 8(6), 501 (CSF); Elfes, A. (1989), Using occupancy grids for mobile robot perception and navigation, Computer 22(6), 46-57.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Führt das gesamte Verfahren aus „Deriving precise orchard maps for unmanned ground vehicles from UAV images“ mit den Standardwerten der Studie auf einer UAV-Punktwolke aus und schreibt eine georeferenzierte probabilistische Belegungskarte (Occupancy Grid) für Bodenroboter:&lt;/p&gt;&lt;ol&gt;&lt;li&gt;eine grobe Tuchsimulation (Szene &lt;i&gt;Relief&lt;/i&gt;, Tuch von 2.0 m) gibt jedem Punkt seine Höhe über dem Boden;&lt;/li&gt;&lt;li&gt;Punkte, die mehr als 0.2 m unter dem Tuch (Ausreißer, Löcher) oder über der Höhe des Roboters (6 m) liegen, werden verworfen;&lt;/li&gt;&lt;li&gt;eine feine Tuchsimulation (Tuch von 0.5 m, Klassifizierungsschwellenwert 0.2 m) der verbleibenden Punkte trennt Boden von Nicht-Boden (Büsche, Stämme, hohes Gras, Hindernisse);&lt;/li&gt;&lt;li&gt;ein Raster von 5 cm mit dem Posterior-Mittelwert der Belegung unter einem Beta-Prior.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;Vor dem groben Durchgang werden grobe niedrige Ausreißer entfernt (Punkte, die mehr als 5 m unter ihrer Umgebung von 10 m liegen und das Tuch festhalten würden); sie zählen unten zu den entfernten Punkten. Längen sind in Metern angegeben und werden umgerechnet, wenn das KBS in Fuß gemessen wird.&lt;/p&gt;&lt;p&gt;Die Punktwolke wird einmal gelesen; die Zwischen-Punktwolken bleiben im Arbeitsspeicher. Mit ausgeschalteter Grove-Verfeinerung und der Tuchsimulation als Boden unter dem Höhenband ergibt es dieselbe Karte wie das grafische Modell &lt;i&gt;Obstanlagenkarte (Modell)&lt;/i&gt;, das grove:csfground, grove:heightfilter, grove:csfground und grove:occupancygrid verkettet und im grafischen Modellierer bearbeitet werden kann.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Der Posterior.&lt;/b&gt; Jede Zelle mit &lt;i&gt;n&lt;/i&gt; Punkten, von denen &lt;i&gt;k&lt;/i&gt; Nicht-Bodenpunkte sind, erhält den Posterior-Mittelwert E = (&amp;alpha; + k) / (&amp;alpha; + &amp;beta; + n) eines Beta(&amp;alpha;, &amp;beta;)-Priors, der durch ihre Punkte aktualisiert wird. Zellen ohne Punkte sind &lt;i&gt;unbekannt&lt;/i&gt; (NoData), nie 0 oder 1.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Datengetriebener Prior&lt;/b&gt; (Groves Lesart der Formulierung der Methode „the prior reflects the binomial distribution of the average points per cell in the categories off-ground and ground, weighted by the inverse average surface densities of the respective partial clouds“): Über die C beobachteten Zellen enthält eine durchschnittliche Zelle N&lt;sub&gt;o&lt;/sub&gt;/C Nicht-Boden- und N&lt;sub&gt;g&lt;/sub&gt;/C Bodenpunkte; die Nicht-Boden- und die Boden-Punktwolke haben mittlere Dichten von N&lt;sub&gt;o&lt;/sub&gt;/C&lt;sub&gt;o&lt;/sub&gt; und N&lt;sub&gt;g&lt;/sub&gt;/C&lt;sub&gt;g&lt;/sub&gt; Punkten je Zelle ihrer eigenen Abdeckung (C&lt;sub&gt;o&lt;/sub&gt;, C&lt;sub&gt;g&lt;/sub&gt;: Zellen mit mindestens einem Nicht-Boden- bzw. Bodenpunkt). Die Division ergibt &amp;alpha; = C&lt;sub&gt;o&lt;/sub&gt;/C und &amp;beta; = C&lt;sub&gt;g&lt;/sub&gt;/C. Der Prior-Mittelwert C&lt;sub&gt;o&lt;/sub&gt;/(C&lt;sub&gt;o&lt;/sub&gt;+C&lt;sub&gt;g&lt;/sub&gt;) ist der Flächenanteil, den die Hindernisse bedecken, unabhängig von der Abtastdichte jeder Oberfläche, und der Prior wiegt zwischen einem und zwei Punkten.&lt;/p&gt;&lt;p&gt;&lt;b&gt;Dämpfung.&lt;/b&gt; E = w&amp;middot;k/n + (1&amp;minus;w)&amp;middot;&amp;alpha;/(&amp;alpha;+&amp;beta;) mit w = n/(n+&amp;alpha;+&amp;beta;): Eine Zelle, die nur ein oder zwei Punkte erfasst haben, bleibt nahe am Prior-Mittelwert (ein einzelner verirrter Punkt kann sie nicht sicher machen), über eine Zelle mit vielen Punkten entscheiden diese.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;UAV-Punktwolke&lt;/dt&gt;&lt;dd&gt;Eine .las/.laz-Punktwolke in einem projizierten KBS, klassifiziert oder nicht: Ihre Klassen werden ersetzt, außer Rauschen (7, 18), das wie zurückgehaltene Punkte ausgelassen wird.&lt;/dd&gt;&lt;dt&gt;Boden unter dem Höhenband (GROUND_METHOD; Standard 1, adaptiv)&lt;/dt&gt;&lt;dd&gt;Wie Schritt 1 den Boden findet, von dem aus das Höhenband gemessen wird: 1, der adaptive Filter von &lt;i&gt;Boden klassifizieren (adaptiv)&lt;/i&gt; mit seinen Standardwerten, der geneigtem Gelände folgt, wo ein Tuch von 2 m darunter hängt (grobe Szene und Auflösung werden dann nicht verwendet); 0, das grobe Tuch der Studie. Der feine Durchgang ist in beiden Fällen eine Tuchsimulation. Auf den 84 Abstimmungsszenen der Obstanlagen-Familie war der adaptive Boden nie schlechter als das grobe Tuch (um höchstens 0.0002 in min(Genauigkeit, Trefferquote)) und hob einen Hang mit 3000 Punkten/m&amp;sup2; von 0.91 auf 0.99.&lt;/dd&gt;&lt;dt&gt;Grobe Szene (Standard Relief)&lt;/dt&gt;&lt;dd&gt;Tuchsteifigkeit beider Durchgänge: Steilhang, Relief oder Flach, wie in grove:csfground. Flach eignet sich für ebene Obstanlagen, Steilhang für Terrassen.&lt;/dd&gt;&lt;dt&gt;Grobe Tuchauflösung (m, Standard 2.0)&lt;/dt&gt;&lt;dd&gt;Größer als der breiteste Busch oder die breiteste Krone, damit das grobe Tuch nicht in sie durchhängt.&lt;/dd&gt;&lt;dt&gt;Toleranz unter dem groben Tuch (m, Standard 0.2)&lt;/dt&gt;&lt;dd&gt;Punkte, die mehr als diesen Wert unter dem groben Tuch liegen, werden verworfen.&lt;/dd&gt;&lt;dt&gt;Maximale Höhe über Grund (m, Standard 6.0)&lt;/dt&gt;&lt;dd&gt;Punkte, die höher als dieser Wert über dem groben Tuch liegen, werden verworfen: Der Roboter fährt unter ihnen hindurch.&lt;/dd&gt;&lt;dt&gt;Feine Tuchauflösung (m, Standard 0.5)&lt;/dt&gt;&lt;dd&gt;Folgt dem Gelände zwischen den Reihen genau.&lt;/dd&gt;&lt;dt&gt;Feiner Klassifizierungsschwellenwert (m, Standard 0.2)&lt;/dt&gt;&lt;dd&gt;Punkte, die höher als dieser Wert über dem feinen Tuch liegen, sind Nicht-Boden: die kleinste Hindernishöhe, die für den Roboter von Bedeutung ist. Gras, das höher ist, zählt als Hindernis (mit der Verfeinerung nur dort, wo etwas im Umkreis von 0.4 m die Mindesthöhe von Hindernissen erreicht, siehe unten).&lt;/dd&gt;&lt;dt&gt;Zellengröße (m, Standard 0.05)&lt;/dt&gt;&lt;dd&gt;Kartenauflösung; siehe grove:occupancygrid.&lt;/dd&gt;&lt;dt&gt;Prior (Standard: datengetrieben)&lt;/dt&gt;&lt;dd&gt;Wie in grove:occupancygrid.&lt;/dd&gt;&lt;dt&gt;Alpha, Beta (erweitert, manueller Prior, Standard 1)&lt;/dt&gt;&lt;dd&gt;Die Pseudozählungen des Priors für Nicht-Boden- und Bodenpunkte, wie in grove:occupancygrid.&lt;/dd&gt;&lt;dt&gt;Grove-Verfeinerung (erweitert, Standard an)&lt;/dt&gt;&lt;dd&gt;Das feine Tuch wird hanggeglättet (die Nachbearbeitung des CSF), damit es sich auf erhöhte ebene Flächen wie Flecken hohen Grases legt, statt sich unter ihnen hindurchzuspannen, was das Gras zu einem Hindernis machen würde. Die Glättung kann das Tuch auch auf sanft gerundete niedrige Büsche heben, daher behält dasselbe Tuch vor der Glättung eine Mitsprache: Ein Punkt ist Nicht-Boden, wenn er mehr als den feinen Schwellenwert über dem geglätteten Tuch &lt;i&gt;oder&lt;/i&gt; 0.5 m oder mehr über dem ungeglätteten liegt. Außerdem zählt ein Bodenpunkt, der den feinen Schwellenwert (0.2 m) oder mehr unter einem Nicht-Bodenpunkt seiner eigenen Kartenzelle liegt, als Nicht-Boden: Er liegt am Fuß einer Buschwand oder unter einer Krone und ist kein befahrbarer Boden. Die fünf folgenden Einstellungen gehören ebenfalls zur Verfeinerung. Aus: die Regel, die Tücher und der Prior der Studie, Nicht-Boden, wenn |Höhe über dem ungeglätteten feinen Tuch| &amp;ge; dem feinen Schwellenwert; mit GROUND_METHOD 0 genau das, was das grafische Modell berechnet. Auf der Obstanlagen-Familie aus docs/accuracy.md fällt die Regel der Studie in Gassen mit hohem Gras auf min(Genauigkeit, Trefferquote) 0.33; mit der Verfeinerung erreicht das schlechteste Mitglied 0.87-0.93.&lt;/dd&gt;&lt;dt&gt;Mittlere Neigung des Gebiets vor den Tuchsimulationen entfernen (DETREND; mit der Verfeinerung, erweitert, Standard an)&lt;/dt&gt;&lt;dd&gt;Eine Ebene, die durch die niedrigen Punkte jeder Säule von 2 m gelegt wird, wird vor beiden Tuchsimulationen abgezogen und danach wieder addiert, sodass die Höhen über dem Boden ihre Bedeutung behalten. Ein Tuch, das auf einen Hang von 15-25 % fallen gelassen wird, hängt Meter unter dem hangaufwärts gelegenen Teil der Punktwolke und macht den Boden dort zum Hindernis; mit entfernter Neigung werden solche Hänge so gut kartiert wie ebene Gebiete (min(P, R) 0.66-0.78 vorher, 0.97-0.99 nachher, gemessen mit dem feinen Tuch über den absoluten Höhen; mit FLATTEN, unten, trifft das feine Tuch ohnehin auf eine ebene Punktwolke, und das Entfernen der Neigung wirkt nur noch auf den Boden unter dem Höhenband). Neigungen unter 2 % bleiben unberührt, sodass nahezu ebene Gebiete genau die Tücher der Methode erhalten. Das Protokoll meldet, wenn eine Neigung entfernt wurde.&lt;/dd&gt;&lt;dt&gt;Feines Tuch über den Höhen über dem Boden des Höhenbands (FLATTEN; mit der Verfeinerung, erweitert, Standard an)&lt;/dt&gt;&lt;dd&gt;Das feine Tuch wird über den Höhen der behaltenen Punkte über dem Boden unter dem Höhenband simuliert statt über ihren absoluten Höhen, sodass es auf jedem Gelände auf eine ebene Punktwolke trifft. Über den absoluten Höhen überspannt das Tuch auf welligem Gelände die Mulden und schneidet die Kuppen (das Entfernen der mittleren Neigung hilft dort nicht), und es startet am niedrigsten behaltenen Punkt, sodass es dort, wo der Boden höher liegt, tiefer fällt und härter aufschlägt. Auf den Validierungsszenen der Obstanlagen-Familie stieg die schlechteste Obstanlage auf welligem Gelände von min(P, R) 0.62-0.65 auf 0.97-0.99, und der ungünstigste Fall der Familie änderte sich um &amp;minus;0.003 bis +0.013 (niedrige Büsche in hohem Gras, in beiden Fällen das schwierigste Mitglied); auf einer hügeligeren Kopie der Familie (8-faches Relief) stieg die schlechteste Szene von 0.47-0.51 auf 0.87-0.89. In Kacheln startet so außerdem das feine Tuch jeder Kachel dort, wo das eines Laufs über das ganze Gebiet startet.&lt;/dd&gt;&lt;dt&gt;Stärke des Nachbarschafts-Priors (NEIGHBOURHOOD; Punkte, mit der Verfeinerung, erweitert, Standard 3, 0 = aus)&lt;/dt&gt;&lt;dd&gt;Bei 600 Punkten/m&amp;sup2; enthält eine Zelle von 5 cm einen oder zwei Punkte und sagt für sich allein wenig aus: Eine Buschzelle, deren einziger Punkt ein durch das Laub gesehener Bodenpunkt ist, erscheint als frei. Mit einer Stärke s &amp;gt; 0 ist der Prior jeder Zelle der Posterior der zusammengefassten Zählungen ihrer acht Nachbarn (m), gewichtet wie s Punkte: E = (s&amp;middot;m + k) / (s + n). Zellen ohne Punkte bleiben unbekannt. Das hebt den ungünstigsten Fall dünner Punktwolken um bis zu 0.06 und lässt dichte (8 und mehr Punkte je Zelle) praktisch unverändert. 3 (vorher: 1) wurde mit der Seitenregel auf den Tuning-Szenen der Obstanlagen-Familie gewählt; auf ihren Validierungsszenen hebt es den ungünstigsten Fall bei 600 Punkten/m&amp;sup2; von 0.868 auf 0.885. 0 ist der zellweise Prior der Methode.&lt;/dd&gt;&lt;dt&gt;Hindernisseiten (SIDE_STEP; m, mit der Verfeinerung, erweitert, Standard 0.1, 0 = aus)&lt;/dt&gt;&lt;dd&gt;Das geglättete Tuch, das sich auf hohes Gras legt, klettert auch an den gerundeten Seiten niedriger Büsche darin hinauf, sodass ein Ring von Zellen um jeden solchen Busch als befahrbar erscheint. Eine Zelle neben einer Hinderniszelle (mit mindestens der Hälfte ihrer Punkte Nicht-Boden), deren höchster Punkt um diesen Wert oder mehr über dem eigenen höchsten Punkt steht, liegt an der Seite dieses Hindernisses: Ihre Punkte 0.15 m oder mehr über dem Boden zählen als Nicht-Boden, wo das geglättete Tuch 0.3 m oder mehr über dem Boden liegt (es ist auf etwas geklettert). Kahler Boden neben einem Busch und der Fuß hoher Büsche, an denen das Tuch nicht hinaufklettert, bleiben unverändert. Auf den Validierungsszenen der Obstanlagen-Familie (docs/accuracy.md) hebt sie das schlechteste Mitglied, niedrige Büsche in hohem Gras, bei jeder Dichte um 0.018-0.025 in min(Genauigkeit, Trefferquote) (1500 Punkte/m&amp;sup2;: 0.882 auf 0.907); beim jeweils besten Schwellenwert jeder Szene fällt bei keinem Mitglied der ungünstigste Fall um mehr als 0.002.&lt;/dd&gt;&lt;dt&gt;Niedriger Bewuchs: Mindesthöhe von Hindernissen (MIN_OBSTACLE_HEIGHT; m, mit der Verfeinerung, erweitert, Standard 0.55, 0 = aus)&lt;/dt&gt;&lt;dd&gt;Gras und Unkraut sind befahrbar: Ein Punkt zählt nur dort als Hindernis, wo ein Punkt im Umkreis von 0.4 m um seine Kartenzelle mindestens so hoch über dem Boden unter dem Höhenband steht. Raues Unkraut, unter dem das feine Tuch hindurchspannt, und glattes, durch das es schneidet, erscheinen sonst in ganzen Fahrgassen als Hindernis; ein Busch, ein Stamm oder ein Pfahl reicht im Umkreis von 0.4 m um jede seiner Zellen über diese Höhe, sodass seine Ränder und durchsichtigen Teile Hindernisse bleiben. Gewählt nach dem ungünstigsten Fall auf den Tuning-Seeds der Obstanlagen-Familie und auf 15 Szenen eines unabhängigen Generators (Unkraut 0.35-0.8 m hoch, Büsche ab 0.65 m); validiert auf Szenen, auf denen keiner der Werte gewählt wurde: Die ungünstigste Szene des unabhängigen Generators stieg von min(Genauigkeit, Trefferquote) 0.672 auf 0.713 (Median 0.940 auf 0.947), und keine Szene der Familie fiel um mehr als 0.002 (docs/accuracy.md). Hindernisse, die überall im Umkreis von 0.4 m niedriger sind (Steine, niedrige Pflöcke, Setzlinge), werden befahrbar: Setzen Sie 0, wo es auf sie ankommt. Unkraut, das höher ist, bleibt ein Hindernis.&lt;/dd&gt;&lt;dt&gt;ROS-Schwellenwerte frei / belegt (FREE_THRESH, OCCUPIED_THRESH; erweitert, Standard 0.196 / 0.65)&lt;/dt&gt;&lt;dd&gt;Für die ROS-Karte, wie in grove:occupancygrid.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Belegungskarte&lt;/b&gt;: float32-GeoTIFF, Kanal 1 = Posterior-Mittelwert E (0 befahrbar bis 1 Hindernis), NoData, wo kein Punkt gefallen ist, im KBS der Eingabe, Ursprung auf die Zellengröße ausgerichtet; von weiß bis schwarz dargestellt.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Klassifizierte Punktwolke&lt;/b&gt; (optional): die vom Höhenfilter behaltenen Punkte, klassifiziert wie in der Karte (2 Boden, 1 Nicht-Boden; Rauschen behält seine Klasse), mit HeightAboveGround über dem (geglätteten) feinen Tuch; alle anderen Attribute unverändert.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Zählungen&lt;/b&gt; (optional): n, k und die Posterior-Standardabweichung.&lt;/li&gt;&lt;li&gt;&lt;b&gt;ROS-Karte&lt;/b&gt; (optional): map_server-YAML + PGM, wie in grove:occupancygrid.&lt;/li&gt;&lt;li&gt;Kennzahlen: KEPT_COUNT, REMOVED_COUNT (Höhenfilter), GROUND_COUNT, OFFGROUND_COUNT (feiner Durchgang), ALPHA_USED, BETA_USED, COVERAGE, CELLS.&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Einschränkungen: Die Photogrammetrie sieht unter dichten Büschen keinen Boden; über diese Zellen entscheiden die Buschpunkte darüber. Gras und Unkraut, die höher als die Mindesthöhe von Hindernissen (0.55 m) sind, sind Hindernisse. Büsche von etwa 1 m oder weniger in Gras von 0.3 m oder mehr sind der schwierigste Fall: Beide Tücher liegen auf dem Gras, der Busch steht nur 0.35-0.65 m darüber, und Teile von ihm können als frei erscheinen (die Seitenregel gibt den größten Teil ihrer Ränder zurück, nicht die Grasspitzen, die die Stimme des ungeglätteten Tuchs zu Hindernissen macht). Die veröffentlichte Karte trennt Hindernisse von befahrbarem Boden bei E = 0.4013 mit Genauigkeit und Trefferquote über 0.97; prüfen Sie Ihre Karte mit &lt;i&gt;Karte anhand gelabelter Flächen bewerten&lt;/i&gt;.&lt;/p&gt;&lt;p&gt;Literatur: Deriving precise orchard maps for unmanned ground vehicles from UAV images (die Methode und ihre Standardwerte); Zhang, W. et al. (2016), An easy-to-use airborne LiDAR data filtering method based on cloth simulation, Remote Sensing 8(6), 501 (CSF); Elfes, A. (1989), Using occupancy grids for mobile robot perception and navigation, Computer 22(6), 46-57.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>OrchardMapTilesAlgorithm</name>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="59"/>
        <source>Occupancy map</source>
        <translation>Belegungskarte</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="60"/>
        <source>Counts (n, k, posterior std)</source>
        <translation>Zählungen (n, k, Posterior-Standardabweichung)</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="63"/>
        <source>ROS maps per tile (map_server YAML)</source>
        <translation>ROS-Karten je Kachel (map_server-YAML)</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="65"/>
        <source>ROS free threshold</source>
        <translation>ROS-Schwellenwert frei</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="66"/>
        <source>ROS occupied threshold</source>
        <translation>ROS-Schwellenwert belegt</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="67"/>
        <source>Prior alpha used</source>
        <translation>Verwendetes Prior-Alpha</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="67"/>
        <source>Prior beta used</source>
        <translation>Verwendetes Prior-Beta</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="67"/>
        <source>Observed cells</source>
        <translation>Beobachtete Zellen</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="67"/>
        <source>Points kept by the height filter</source>
        <translation>Vom Höhenfilter behaltene Punkte</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="67"/>
        <source>Points removed by the height filter</source>
        <translation>Vom Höhenfilter entfernte Punkte</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="67"/>
        <source>Ground points (fine pass)</source>
        <translation>Bodenpunkte (feiner Durchgang)</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="83"/>
        <source>No occupancy map output was given. Choose a .tif or .vrt file.</source>
        <translation>Es wurde keine Ausgabe für die Belegungskarte angegeben. Wählen Sie eine .tif- oder .vrt-Datei.</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="93"/>
        <source>Cloth simulations and occupancy counts in tiles</source>
        <translation>Tuchsimulationen und Belegungszählung in Kacheln</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="99"/>
        <source>{0} tiles; {1} observed cells; prior Beta({2:.4g}, {3:.4g}) over the whole area.</source>
        <translation>{0} Kacheln; {1} beobachtete Zellen; Prior Beta({2:.4g}, {3:.4g}) über das ganze Gebiet.</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="108"/>
        <source>Occupancy probability</source>
        <translation>Belegungswahrscheinlichkeit</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="111"/>
        <source>Occupancy counts (n, k, posterior std)</source>
        <translation>Belegungszählungen (n, k, Posterior-Standardabweichung)</translation>
    </message>
    <message>
        <location filename="../algorithms/orchard_map_tiles.py" line="114"/>
        <source>{0} ROS maps in {1}</source>
        <translation>{0} ROS-Karten in {1}</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="211"/>
        <source>UAV orchard map in tiles (large areas)</source>
        <translation>UAV-Obstanlagenkarte in Kacheln (große Gebiete)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="212"/>
        <source>&lt;p&gt;The orchard map of &lt;i&gt;UAV orchard map (two-pass CSF &amp;rarr; occupancy)&lt;/i&gt; over a whole estate, tile by tile with buffers, in parallel on Dask. Each tile runs the single-cloud chain on its buffered points and counts n and k in its own cells; the data-driven prior is then taken over the counts of all tiles (it counts observed cells, cells with off-ground and cells with ground points, which add up over the tiles), so the mosaic is the map one run over the whole area gives where the buffer suffices.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Point clouds (INPUT)&lt;/dt&gt;&lt;dd&gt;A folder of .las/.laz files or several files in one projected CRS; see grove:csfgroundtiles.&lt;/dd&gt;&lt;dt&gt;Ground under the height band (GROUND_METHOD; default 1, adaptive), Coarse scene (default Relief), Coarse cloth resolution (m, default 2.0), Tolerance below the coarse cloth (m, default 0.2), Maximum height above ground (m, default 6.0), Fine cloth resolution (m, default 0.5), Fine classification threshold (m, default 0.2), Cell size (m, default 0.05)&lt;/dt&gt;&lt;dd&gt;As in grove:orchardmap.&lt;/dd&gt;&lt;dt&gt;Prior (default: data-driven), Alpha, Beta (advanced, manual prior, default 1)&lt;/dt&gt;&lt;dd&gt;As in grove:orchardmap; the data-driven prior is that of the whole area.&lt;/dd&gt;&lt;dt&gt;Grove refinement (advanced, default on), Remove the site&apos;s mean tilt (DETREND; advanced, default on), Fine cloth over the heights above the band&apos;s ground (FLATTEN; advanced, default on), Neighbourhood prior strength (NEIGHBOURHOOD; points, advanced, default 3), Obstacle sides (SIDE_STEP; m, advanced, default 0.1), Low vegetation: minimum obstacle height (MIN_OBSTACLE_HEIGHT; m, advanced, default 0.55)&lt;/dt&gt;&lt;dd&gt;As in grove:orchardmap. The tilt is that of each tile with its buffer; the neighbourhood of a cell on a tile&apos;s edge includes the neighbouring tile&apos;s cells.&lt;/dd&gt;&lt;dt&gt;Tile size (TILE_SIZE; m, default 0 = automatic)&lt;/dt&gt;&lt;dd&gt;Snapped to a multiple of the cell size and of both cloth resolutions, so that the tiles&apos; maps lie on one grid. 0 chooses the largest tile whose buffered points and cells need about 2 GiB of memory; a tile size whose estimate exceeds a worker&apos;s memory is refused before any work.&lt;/dd&gt;&lt;dt&gt;Buffer around each tile (BUFFER; m, default 30)&lt;/dt&gt;&lt;dd&gt;Points this far around a tile are read with it but not counted: both cloth simulations&apos; edge effects (at least 10 coarse cloth cells, 20 m) and the 10 m neighbourhood of the low-outlier test.&lt;/dd&gt;&lt;dt&gt;Workers (WORKERS, default 0 = one per core), Dask scheduler address (SCHEDULER, optional, default empty)&lt;/dt&gt;&lt;dd&gt;As in grove:csfgroundtiles.&lt;/dd&gt;&lt;dt&gt;ROS maps per tile (ROS_MAPS, default off)&lt;/dt&gt;&lt;dd&gt;Also writes one ROS map_server map (YAML + PGM) per tile into ros/ in the output folder (one map of a whole estate at 5 cm would not fit a PGM).&lt;/dd&gt;&lt;dt&gt;ROS free / occupied thresholds (FREE_THRESH, OCCUPIED_THRESH; advanced, defaults 0.196 / 0.65)&lt;/dt&gt;&lt;dd&gt;As in grove:occupancygrid.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Occupancy map&lt;/b&gt;: the mosaic of the posterior mean occupancy (a .vrt of the per-tile GeoTIFFs in occupancy/, or one tiled, compressed GeoTIFF), nodata where no point fell.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Counts&lt;/b&gt; (optional): n, k and the posterior standard deviation, the same way.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Output folder&lt;/b&gt; (OUTPUT_FOLDER): the per-tile maps and the counts of each tile; resumable as in grove:csfgroundtiles.&lt;/li&gt;&lt;li&gt;Numbers: TILES (number of tiles), POINTS (number of points), KEPT_COUNT, REMOVED_COUNT (height filter), GROUND_COUNT (fine pass), ALPHA_USED, BETA_USED (the prior used), CELLS (observed cells).&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;References: Deriving precise orchard maps for unmanned ground vehicles from UAV images (the method); Zhang, W. et al. (2016), An easy-to-use airborne LiDAR data filtering method based on cloth simulation, Remote Sensing 8(6), 501; Roussel, J.-R. et al. (2020), lidR: An R package for analysis of Airborne Laser Scanning (ALS) data, Remote Sensing of Environment 251, 112061 (tiles with buffers).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Die Obstanlagenkarte von &lt;i&gt;UAV-Obstanlagenkarte (zweistufiger CSF &amp;rarr; Belegung)&lt;/i&gt; über einen ganzen Betrieb, Kachel für Kachel mit Puffern, parallel auf Dask. Jede Kachel führt die Verarbeitungskette für einzelne Punktwolken auf ihren gepufferten Punkten aus und zählt n und k in ihren eigenen Zellen; der datengetriebene Prior wird dann über die Zählungen aller Kacheln bestimmt (er zählt beobachtete Zellen, Zellen mit Nicht-Boden- und Zellen mit Bodenpunkten, die sich über die Kacheln aufsummieren), sodass das Mosaik überall, wo der Puffer ausreicht, die Karte ist, die ein einziger Lauf über das ganze Gebiet ergibt.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Punktwolken (INPUT)&lt;/dt&gt;&lt;dd&gt;Ein Ordner mit .las/.laz-Dateien oder mehrere Dateien in einem einzigen projizierten KBS; siehe grove:csfgroundtiles.&lt;/dd&gt;&lt;dt&gt;Boden unter dem Höhenband (GROUND_METHOD; Standard 1, adaptiv), Grobe Szene (Standard Relief), Grobe Tuchauflösung (m, Standard 2.0), Toleranz unter dem groben Tuch (m, Standard 0.2), Maximale Höhe über Grund (m, Standard 6.0), Feine Tuchauflösung (m, Standard 0.5), Feiner Klassifizierungsschwellenwert (m, Standard 0.2), Zellengröße (m, Standard 0.05)&lt;/dt&gt;&lt;dd&gt;Wie in grove:orchardmap.&lt;/dd&gt;&lt;dt&gt;Prior (Standard: datengetrieben), Alpha, Beta (erweitert, manueller Prior, Standard 1)&lt;/dt&gt;&lt;dd&gt;Wie in grove:orchardmap; der datengetriebene Prior ist der des ganzen Gebiets.&lt;/dd&gt;&lt;dt&gt;Grove-Verfeinerung (erweitert, Standard an), Mittlere Neigung des Gebiets entfernen (DETREND; erweitert, Standard an), Feines Tuch über den Höhen über dem Boden des Höhenbands (FLATTEN; erweitert, Standard an), Stärke des Nachbarschafts-Priors (NEIGHBOURHOOD; Punkte, erweitert, Standard 3), Hindernisseiten (SIDE_STEP; m, erweitert, Standard 0.1), Niedriger Bewuchs: Mindesthöhe von Hindernissen (MIN_OBSTACLE_HEIGHT; m, erweitert, Standard 0.55)&lt;/dt&gt;&lt;dd&gt;Wie in grove:orchardmap. Die Neigung ist die jeder Kachel mit ihrem Puffer; die Nachbarschaft einer Zelle am Rand einer Kachel schließt die Zellen der Nachbarkachel ein.&lt;/dd&gt;&lt;dt&gt;Kachelgröße (TILE_SIZE; m, Standard 0 = automatisch)&lt;/dt&gt;&lt;dd&gt;Auf ein Vielfaches der Zellengröße und beider Tuchauflösungen gerundet, sodass die Karten der Kacheln auf einem gemeinsamen Raster liegen. 0 wählt die größte Kachel, deren gepufferte Punkte und Zellen etwa 2 GiB Arbeitsspeicher benötigen; eine Kachelgröße, deren Schätzung den Arbeitsspeicher eines Workers übersteigt, wird vor Beginn der Arbeit abgelehnt.&lt;/dd&gt;&lt;dt&gt;Puffer um jede Kachel (BUFFER; m, Standard 30)&lt;/dt&gt;&lt;dd&gt;Punkte in diesem Abstand um eine Kachel werden mit ihr gelesen, aber nicht gezählt: für die Randeffekte beider Tuchsimulationen (mindestens 10 Zellen des groben Tuchs, 20 m) und die Umgebung von 10 m des Tests auf niedrige Ausreißer.&lt;/dd&gt;&lt;dt&gt;Worker-Prozesse (WORKERS, Standard 0 = einer je Kern), Adresse des Dask-Schedulers (SCHEDULER, optional, Standard leer)&lt;/dt&gt;&lt;dd&gt;Wie in grove:csfgroundtiles.&lt;/dd&gt;&lt;dt&gt;ROS-Karten je Kachel (ROS_MAPS, Standard aus)&lt;/dt&gt;&lt;dd&gt;Schreibt zusätzlich je Kachel eine ROS-map_server-Karte (YAML + PGM) nach ros/ im Ausgabeordner (eine einzige Karte eines ganzen Betriebs mit 5 cm würde nicht in ein PGM passen).&lt;/dd&gt;&lt;dt&gt;ROS-Schwellenwerte frei / belegt (FREE_THRESH, OCCUPIED_THRESH; erweitert, Standard 0.196 / 0.65)&lt;/dt&gt;&lt;dd&gt;Wie in grove:occupancygrid.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Belegungskarte&lt;/b&gt;: das Mosaik des Posterior-Mittelwerts der Belegung (ein .vrt der GeoTIFFs je Kachel in occupancy/ oder ein einziges gekacheltes, komprimiertes GeoTIFF), NoData, wo kein Punkt gefallen ist.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Zählungen&lt;/b&gt; (optional): n, k und die Posterior-Standardabweichung, auf dieselbe Weise.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Ausgabeordner&lt;/b&gt; (OUTPUT_FOLDER): die Karten und Zählungen jeder Kachel; fortsetzbar wie in grove:csfgroundtiles.&lt;/li&gt;&lt;li&gt;Kennzahlen: TILES (Anzahl der Kacheln), POINTS (Anzahl der Punkte), KEPT_COUNT, REMOVED_COUNT (Höhenfilter), GROUND_COUNT (feiner Durchgang), ALPHA_USED, BETA_USED (der verwendete Prior), CELLS (beobachtete Zellen).&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Literatur: Deriving precise orchard maps for unmanned ground vehicles from UAV images (die Methode); Zhang, W. et al. (2016), An easy-to-use airborne LiDAR data filtering method based on cloth simulation, Remote Sensing 8(6), 501; Roussel, J.-R. et al. (2020), lidR: An R package for analysis of Airborne Laser Scanning (ALS) data, Remote Sensing of Environment 251, 112061 (Kacheln mit Puffern).&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>PalmInventoryAlgorithm</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="215"/>
        <source>Palm inventory from a UAV point cloud</source>
        <translation>Palmeninventur aus einer UAV-Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="71"/>
        <source>Input point cloud</source>
        <translation>Eingabe-Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="72"/>
        <source>Resolution (m)</source>
        <translation>Auflösung (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="74"/>
        <source>Voxel size (m, 0 = off)</source>
        <translation>Voxelgröße (m, 0 = aus)</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="156"/>
        <source>Palms</source>
        <translation>Palmen</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="89"/>
        <source>Crowns</source>
        <translation>Kronen</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="92"/>
        <source>Canopy height model</source>
        <translation>Kronenhöhenmodell</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="95"/>
        <source>Number of palms</source>
        <translation>Anzahl der Palmen</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="98"/>
        <source>Ground from</source>
        <translation>Boden aus</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="115"/>
        <source>The model file &apos;{0}&apos; does not exist.</source>
        <translation>Die Modelldatei '{0}' existiert nicht.</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="119"/>
        <source>Reading the point cloud</source>
        <translation>Lese die Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="129"/>
        <source>{0} of {1} points used; ground from {2}; {3} palms.</source>
        <translation>{0} von {1} Punkten verwendet; Boden aus {2}; {3} Palmen.</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="142"/>
        <source>No tree top reaches the minimum height of {0:g} m: the outputs are empty. Lower MIN_HEIGHT or check the cloud&apos;s ground classification.</source>
        <translation>Keine Baumspitze erreicht die Mindesthöhe von {0:g} m: Die Ausgaben sind leer. Verringern Sie MIN_HEIGHT oder prüfen Sie die Bodenklassifizierung der Punktwolke.</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="149"/>
        <source>Writing the outputs</source>
        <translation>Schreibe die Ausgaben</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="155"/>
        <source>Canopy height</source>
        <translation>Kronenhöhe</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="29"/>
        <source>Voxel filter</source>
        <translation>Voxelfilter</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="30"/>
        <source>Classifying points with the model</source>
        <translation>Klassifiziere Punkte mit dem Modell</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="31"/>
        <source>Ground: using the existing class 2</source>
        <translation>Boden: verwende die vorhandene Klasse 2</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="32"/>
        <source>Ground: cloth simulation (no class 2 in the cloud)</source>
        <translation>Boden: Tuchsimulation (keine Klasse 2 in der Punktwolke)</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="39"/>
        <source>Tree detection (pouring and ray correction)</source>
        <translation>Baumerkennung (Pouring und Strahlenkorrektur)</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="77"/>
        <source>Trained point classifier</source>
        <translation>Trainierter Punktklassifikator</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="80"/>
        <source>Palm classes of the classifier</source>
        <translation>Palmenklassen des Klassifikators</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="82"/>
        <source>Ground classes</source>
        <translation>Bodenklassen</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="34"/>
        <source>Ground: adaptive filter (no class 2 in the cloud)</source>
        <translation>Boden: adaptiver Filter (keine Klasse 2 in der Punktwolke)</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="75"/>
        <source>Ground (when the cloud has no ground class)</source>
        <translation>Boden (wenn die Punktwolke keine Bodenklasse hat)</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="96"/>
        <source>Gaussian smoothing window used (m)</source>
        <translation>Verwendetes Gauß-Glättungsfenster (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="131"/>
        <source>Gaussian window {0:.2f} m (sigma {1:.2f} m).</source>
        <translation>Gauß-Fenster {0:.2f} m (Sigma {1:.2f} m).</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="36"/>
        <source>Heights: checking the cloth&apos;s terrain with the adaptive filter</source>
        <translation>Höhen: Prüfen des Geländes des Tuchs mit dem adaptiven Filter</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory.py" line="136"/>
        <source>The cloth lay more than 1 m below the checked terrain on {0:.0%} of the area (steep slopes): the palm heights and the canopy height model are measured against the checked terrain ({1} tops below the minimum height on it were dropped).</source>
        <translation>Das Tuch lag auf {0:.0%} der Fläche mehr als 1 m unter dem geprüften Gelände (steile Hänge): die Palmenhöhen und das Kronenhöhenmodell werden gegen das geprüfte Gelände gemessen ({1} Spitzen unter der Mindesthöhe darauf entfielen).</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="216"/>
        <source>&lt;p&gt;Maps single palms (position, height, crown) from a UAV photogrammetric point cloud in one run, following Kattenborn et al. (2014):&lt;/p&gt;&lt;ol&gt;&lt;li&gt;&lt;b&gt;ground&lt;/b&gt;: the cloud's class-2 points when it has them, otherwise a cloth simulation (as &lt;i&gt;Classify ground&lt;/i&gt;, 2 m cloth, scene relief, class threshold 0.3 m); with a trained classifier (&lt;i&gt;Model&lt;/i&gt;) every point is classified, ground clusters smaller than 0.5 m are removed and only palm points (class 5) build the surface, so undergrowth and broadleaf trees are left out;&lt;/li&gt;&lt;li&gt;&lt;b&gt;canopy height model&lt;/b&gt; at 0.25 m (as &lt;i&gt;Canopy height model&lt;/i&gt;);&lt;/li&gt;&lt;li&gt;&lt;b&gt;trees&lt;/b&gt; by pouring with ray-based crown correction (as &lt;i&gt;Detect trees by pouring&lt;/i&gt;) with palm defaults that scale themselves to the plantation: the &lt;b&gt;crown spacing&lt;/b&gt; &lt;i&gt;s&lt;/i&gt; is estimated from the canopy height model, the smoothing and the windows follow it, the maxima of one crown (frond arches, a flat top, a spear) are merged when their union is round, and &lt;b&gt;blob markers&lt;/b&gt; keep touching crowns apart. The positions are taken on the surface (canopy height plus terrain), so a slope does not pull them downhill.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;The clouds stay in memory; progress shows the current step and Cancel stops within a fraction of a second without writing anything.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Input point cloud&lt;/dt&gt;&lt;dd&gt;A .las/.laz file in a projected CRS (metres), classified or not.&lt;/dd&gt;&lt;dt&gt;Resolution (m, default 0.25)&lt;/dt&gt;&lt;dd&gt;Cell size of the canopy height model.&lt;/dd&gt;&lt;dt&gt;Voxel size (m, default 0.1; 0 = off)&lt;/dt&gt;&lt;dd&gt;The cloud is first thinned to one point per voxel, as in the paper: an even density and faster steps, at most a few centimetres lower canopy.&lt;/dd&gt;&lt;dt&gt;Ground (GROUND_METHOD; default 0, cloth simulation)&lt;/dt&gt;&lt;dd&gt;When the cloud has no ground class and no model is given: 0, the paper's cloth simulation (2 m cloth, scene relief, class threshold 0.3 m); 1, the adaptive filter of &lt;i&gt;Classify ground (adaptive)&lt;/i&gt;, which follows slopes and terraces. The cloth hangs below 15-25° slopes, which TERRAIN_CHECK corrects for the heights; the adaptive filter took a closed canopy of interlocking crowns for ground in one scene of 144 unclassified generated plantations.&lt;/dd&gt;&lt;dt&gt;Check the cloth's terrain for the heights (TERRAIN_CHECK; advanced, default on)&lt;/dt&gt;&lt;dd&gt;With the cloth simulation (GROUND_METHOD 0 on a cloud without ground points), the palms are found on the cloth's canopy heights, but their heights, and the canopy height model written, are measured against the cloth's terrain raised where a checked terrain lies 0.3 m or more above it (fully from 1 m). The checked terrain is the cloth's ground points plus those of the adaptive filter that agree with them: an adaptive ground point is kept when it lies at most 0.5 m + 0.8 × its distance above the cloth's ground nearby (on a grid of 1 m cells, up to 10 cells): terrain may rise that steeply, crowns rise faster. A top whose height on the checked terrain is below the minimum height is dropped (bare ground under a hanging cloth). On 144 unclassified generated plantations that no value was chosen on, the worst mean height error of a scene fell from 14.7 m to 0.73 m (median 0.36 m to 0.18 m); the positions are the same, the mapping accuracy rose in 37 scenes and fell in none; the chain takes 1.2-1.6 times as long (more at higher densities). The log says on how much of the area the cloth lay more than 1 m below the checked terrain. Off: the cloth's terrain alone, as in the paper.&lt;/dd&gt;&lt;dt&gt;Model (optional)&lt;/dt&gt;&lt;dd&gt;A trained multi-scale classifier (.json, from &lt;i&gt;Train a multi-scale point classifier&lt;/i&gt;). Empty: no classification; every vegetation above the minimum height can become a tree.&lt;/dd&gt;&lt;dt&gt;Palm classes and ground classes of the classifier (PALM_CLASSES, GROUND_CLASSES; advanced, default &quot;5&quot; and &quot;2&quot;)&lt;/dt&gt;&lt;dd&gt;Which class codes of the model's labels are palms (they alone build the canopy surface) and ground (the terrain); comma lists. Set them when the model was trained on other codes, for example PALM_CLASSES=3 for a model trained on &quot;1,2,3&quot; with the palms in class 3. Without a model, GROUND_CLASSES says which existing classes of the cloud are ground.&lt;/dd&gt;&lt;dt&gt;Gaussian smoothing window (m, default 0 = automatic)&lt;/dt&gt;&lt;dd&gt;The canopy height model is smoothed with a Gaussian whose window of this many metres spans ±3 sigma: &lt;b&gt;sigma = window / 6&lt;/b&gt;, the same at every resolution. &lt;b&gt;0 (default): automatic&lt;/b&gt;, sigma = SMOOTHING_SCALE (0.12) times the crown spacing, e.g. 0.9 m for palms 8 m apart, or the scale SMOOTHING_CHOICES picks (below); the window used is reported (SMOOTHING_USED, m). A number fixes it (5 m, sigma 0.83 m, is the paper's palm setting of 20 px at 0.25 m); a window of one cell or less = no smoothing. Smoothing removes the small maxima of fronds; too much merges neighbouring palms.&lt;/dd&gt;&lt;dt&gt;Minimum tree height (m, default 3.5)&lt;/dt&gt;&lt;dd&gt;Lower maxima are no trees, and crowns stop at this height, except the low crowns of LOW_TOP_DEPTH (below).&lt;/dd&gt;&lt;dt&gt;Maximum crown radius (m, default 7; 0 = automatic)&lt;/dt&gt;&lt;dd&gt;Longest ray; bounds a crown. 0: the crown spacing, at least 3 m.&lt;/dd&gt;&lt;dt&gt;Number of rays (default 32)&lt;/dt&gt;&lt;dd&gt;Vertices of each crown polygon (one ray every 11.25°).&lt;/dd&gt;&lt;dt&gt;Top window radius (m, default 1.75, advanced)&lt;/dt&gt;&lt;dd&gt;A fixed top window, used only when TOP_WINDOW is 0: a top must be the highest smoothed cell within this radius. 0 = off.&lt;/dd&gt;&lt;dt&gt;Minimum prominence of a top (m, default 0.03, advanced)&lt;/dt&gt;&lt;dd&gt;A top must rise this much above the saddle to any higher neighbouring crown (0.03 m: rounding noise only; the shape rule below merges the arches of a crown).&lt;/dd&gt;&lt;dt&gt;Merge distance / prominence (MERGE_DISTANCE, MERGE_PROMINENCE; m, default 0 = off / 2, advanced)&lt;/dt&gt;&lt;dd&gt;Tops closer than the distance to a higher top are one crown unless the saddle between them is deeper than the prominence (the former palm rule, 4 m; replaced by the shape rule).&lt;/dd&gt;&lt;dt&gt;Top depth (TOP_DEPTH; m, default 0.75, advanced)&lt;/dt&gt;&lt;dd&gt;The tree position is the centroid of the crown cells within this height below the top on the smoothed surface that connect to the highest one (the centre of a palm's ring of fronds rather than one frond; two tops in one crown do not put the tree between them); 0 = the highest cell.&lt;/dd&gt;&lt;dt&gt;Ray-based crown correction (default on) and its thresholds (SADDLE_RISE, RADIUS_TOLERANCE, MIN_BORDER_ANGLE; advanced)&lt;/dt&gt;&lt;dd&gt;From each top &lt;i&gt;N&lt;/i&gt; rays run outwards until they leave the tree's segment, reach the maximum radius, or cross a saddle (the smoothed height rises again by more than &lt;b&gt;0.5 m&lt;/b&gt;: a leak into the next crown is cut there). A border point is then reset to the median radius of its four neighbouring rays when it deviates by more than &lt;b&gt;35 %&lt;/b&gt; (0.35) of the tree's median radius both from its neighbours and from that median, or when the angle at it between its neighbouring border points is sharper than &lt;b&gt;60°&lt;/b&gt;. The corrected border points form the crown polygon.&lt;/dd&gt;&lt;dt&gt;Crown scale (SMOOTHING_SCALE, DEFAULT_SPACING; advanced, default 0.12 and 9 m)&lt;/dt&gt;&lt;dd&gt;The crown spacing &lt;i&gt;s&lt;/i&gt; is estimated from the canopy height model: the spacing sqrt(canopy area / number of maxima) of the maxima of the model smoothed with a sigma of 0.18 &lt;i&gt;s&lt;/i&gt; (a fixed point), checked against the number of blobs (MARKER_SCALE) and at least 0.9 times the median distance between neighbouring maxima (where ground shows between the crowns), and how it grows with the palm height, &lt;i&gt;s(h)&lt;/i&gt;. Where the canopy shows a planting grid (peaks of its autocorrelation), &lt;i&gt;s&lt;/i&gt; is raised to the square root of the grid's area per palm when that is larger, so young palms and crowns split into several maxima do not shrink it; the log reports the grid. Where no grid is found near &lt;i&gt;s&lt;/i&gt; (the separate fronds of young palms give a first spacing of 2-3 m on a 9 m grid), the grid is searched again from 2 and 4 times &lt;i&gt;s&lt;/i&gt;, and used when its shortest step is more than 2.5 &lt;i&gt;s&lt;/i&gt; and the crown blobs at its scale number about one per grid position. The automatic smoothing sigma is SMOOTHING_SCALE times &lt;i&gt;s&lt;/i&gt;. With fewer than 12 maxima (a few palms) DEFAULT_SPACING (m, a usual planting spacing) is assumed.&lt;/dd&gt;&lt;dt&gt;Smoothing choices (SMOOTHING_CHOICES; advanced, default 0.09, 0.1, 0.11, 0.12)&lt;/dt&gt;&lt;dd&gt;With the automatic smoothing (a window of 0), the palms are found at SMOOTHING_SCALE and at each of these sigmas (fractions of the crown spacing &lt;i&gt;s&lt;/i&gt;), and another scale replaces SMOOTHING_SCALE when its palms cover the canopy with at least 20 % fewer flaws: canopy farther than 0.7 &lt;i&gt;s&lt;/i&gt; from every palm (a palm missed there) and palms closer than 0.5 &lt;i&gt;s&lt;/i&gt; to another (a crown split in two, counted half). No reference trees are needed. Crowns much wider than their spacing want less smoothing than mixed stands, and no one scale suits every plantation: on 240 fresh validation scenes the choice raised 10 and lowered none. The log reports the scale chosen. Empty: SMOOTHING_SCALE alone. Each scale finds its palms' tops once more (the crowns are drawn only for the scale kept): 2.0-2.5 times the detection's time, about a tenth of the inventory's (9-16 %) on an unclassified cloud (docs/benchmarks.md).&lt;/dd&gt;&lt;dt&gt;Top window as a fraction of the crown spacing (TOP_WINDOW; advanced, default 0.25)&lt;/dt&gt;&lt;dd&gt;A top must be the highest smoothed cell within TOP_WINDOW times &lt;i&gt;s(h)&lt;/i&gt; at its height. 0: use the fixed radius.&lt;/dd&gt;&lt;dt&gt;Shape merging (SHAPE_MERGE, MAX_ELONGATION, SHAPE_MERGE_PROMINENCE; advanced, default 1.4, 1.5 and 2 m)&lt;/dt&gt;&lt;dd&gt;A top less than SHAPE_MERGE_PROMINENCE (m) above the saddle to a higher neighbour joins it when their union still looks like one crown: at most SHAPE_MERGE times &lt;i&gt;s(h)&lt;/i&gt;² in area and at most MAX_ELONGATION (the square root of the ratio of its second moments) elongated. The arches of one palm are sectors of a round crown; two neighbours are an elongated pair. 0 = off.&lt;/dd&gt;&lt;dt&gt;Fragments (FRAGMENT_AREA, FRAGMENT_DISTANCE; advanced, default 0.35 and 0.6)&lt;/dt&gt;&lt;dd&gt;A crown smaller than FRAGMENT_AREA times &lt;i&gt;s&lt;/i&gt;² whose top lies within FRAGMENT_DISTANCE times &lt;i&gt;s&lt;/i&gt; of a higher, larger crown's top joins it (the fronds of a low palm that rise above the minimum height around a centre below it). 0 = off.&lt;/dd&gt;&lt;dt&gt;Blob markers (MARKER_SCALE; advanced, default 0.28)&lt;/dt&gt;&lt;dd&gt;The maxima of the scale-normalised Laplacian of Gaussian of the canopy height model at sigma = MARKER_SCALE times &lt;i&gt;s&lt;/i&gt; (about the crown radius over the square root of 2) mark crowns: such a blob holds a whole crown, arches round a central pit or a narrow spear on top included. No merge of two groups that each hold a marker is made (by the top window, the prominence or the shape; only MIN_TOP_DISTANCE below overrides it), so touching crowns stay apart and a young palm on the skirt of a taller neighbour keeps its top; where crowns interlock, the smoothed maxima vanish faster than the crowns and the spacing is taken from the number of blobs when that is 13-30 % smaller. 0 = off.&lt;/dd&gt;&lt;dt&gt;Closest tops of two trees (MIN_TOP_DISTANCE; advanced, default 0.35)&lt;/dt&gt;&lt;dd&gt;Two tops closer than MIN_TOP_DISTANCE times &lt;i&gt;s(h)&lt;/i&gt; at the lower one's height are one palm, the lower joining the higher, even when each holds a blob marker: a wide crown can give two blobs 2-3 m apart, while on the tuning plantations no two neighbouring palms stood closer than 0.42 &lt;i&gt;s(h)&lt;/i&gt;. 0 = off.&lt;/dd&gt;&lt;dt&gt;Markers without a top (ORPHAN_DISTANCE, ORPHAN_DROP; advanced, default 0.6 and 1 m)&lt;/dt&gt;&lt;dd&gt;A blob marker farther than ORPHAN_DISTANCE times &lt;i&gt;s&lt;/i&gt; from every top, where the smoothed canopy height model lies more than ORPHAN_DROP (m) below the top of the crown segment holding it, becomes a palm of its own, and that segment is shared between its tops by distance: a palm between taller neighbours whose smoothed surface rises all the way to a neighbour's top has no top of its own. Such a palm is placed at its marker, which lies downhill of its top (0.5-0.6 m in the median, 1-1.3 m at the 90th percentile), and its crown is cut short on the side of the taller neighbour. On the validation plantations it cut the omissions from 78 to 59 and added one commission. 0 = off.&lt;/dd&gt;&lt;dt&gt;Low crowns (LOW_TOP_DEPTH; advanced, default 0.5 m)&lt;/dt&gt;&lt;dd&gt;The smoothing lowers the peak of a small crown, so a young palm whose top reaches the minimum height can have no smoothed cell above it and be missed. A second pour from MIN_HEIGHT minus LOW_TOP_DEPTH adds each of its tops that lies outside every crown already found, with its part of the second segment, when the unsmoothed canopy height there reaches MIN_HEIGHT. The crowns already found stay as they are. 0 = off.&lt;/dd&gt;&lt;dt&gt;Gap tops (GAP_DISTANCE; advanced, default 0.7)&lt;/dt&gt;&lt;dd&gt;After the palms are found (and the smoothing chosen), every connected area of canopy above the minimum height that lies farther than GAP_DISTANCE times &lt;i&gt;s&lt;/i&gt; from every palm, and is at least 0.02 &lt;i&gt;s&lt;/i&gt;² large, gets a palm at its highest cell (on the canopy height model smoothed with a sigma of 0.03 &lt;i&gt;s&lt;/i&gt;) when nothing within 0.2 &lt;i&gt;s&lt;/i&gt; is higher and it lies 0.5 &lt;i&gt;s&lt;/i&gt; inside the raster: a short palm beside palms several metres taller, whose top the smoothing and the blob markers lose. It is placed at the centre of the cells within 0.35 &lt;i&gt;s&lt;/i&gt; and 1.5 m below its top (no higher), and shares the crown segment holding it by distance. At 0.7 these are the gaps that SMOOTHING_CHOICES counts. It needs a crown spacing estimated from 12 maxima or more. On the 1075 tuning scenes it raised 59 and lowered 3 (by at most 0.012), on 192 fresh ones it raised 15 and lowered none; the log says how many palms it added. 0 = off.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Palms&lt;/b&gt; (points) with tree_id, height (highest canopy height within the crown, m), crown_area (m²), crown_diameter (m) and rays_corrected; optionally the &lt;b&gt;crowns&lt;/b&gt; (polygons) and the &lt;b&gt;canopy height model&lt;/b&gt;. &lt;i&gt;GROUND_SOURCE&lt;/i&gt; says where the ground came from (classes, csf or model); &lt;i&gt;TREE_COUNT&lt;/i&gt; is the number of palms; &lt;i&gt;SMOOTHING_USED&lt;/i&gt; the Gaussian smoothing window used (m).&lt;/p&gt;&lt;h3&gt;Accuracy&lt;/h3&gt;&lt;p&gt;On 240 generated plantations that no default was chosen on (16 kinds: crown shapes, touching and separated crowns, tilt, slopes, undergrowth, gaps, holes, blocks; 30-1000 points/m²) the mapping accuracy against every tree is 1.0 in the median scene and 0.97 in the worst (a plantation with broadleaf trees); every scene reaches 0.95. Earlier sets of such scenes went down to 0.79-0.82 where crowns of 9-11 m interlock at 1.33 times their spacing. Median position error 0.15 m, median height error 0.14 m. The palm values are not for forests: use grove:pouringtrees there. See docs/accuracy.md.&lt;/p&gt;&lt;p&gt;Reference: Kattenborn, T., Sperlich, M., Bataua, K. &amp; Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Kartiert einzelne Palmen (Position, Höhe, Krone) aus einer photogrammetrischen UAV-Punktwolke in einem Durchlauf, nach Kattenborn et al. (2014):&lt;/p&gt;&lt;ol&gt;&lt;li&gt;&lt;b&gt;Boden&lt;/b&gt;: die Punkte der Klasse 2 der Punktwolke, wenn sie welche hat, andernfalls eine Tuchsimulation (wie &lt;i&gt;Boden klassifizieren&lt;/i&gt;, Tuch von 2 m, Szene Relief, Klassifizierungsschwellenwert 0.3 m); mit einem trainierten Klassifikator (&lt;i&gt;Modell&lt;/i&gt;) wird jeder Punkt klassifiziert, Bodencluster kleiner als 0.5 m werden entfernt, und nur Palmenpunkte (Klasse 5) bilden die Oberfläche, sodass Unterwuchs und Laubbäume außen vor bleiben;&lt;/li&gt;&lt;li&gt;&lt;b&gt;Kronenhöhenmodell&lt;/b&gt; mit 0.25 m (wie &lt;i&gt;Kronenhöhenmodell&lt;/i&gt;);&lt;/li&gt;&lt;li&gt;&lt;b&gt;Bäume&lt;/b&gt; per Pouring mit strahlenbasierter Kronenkorrektur (wie &lt;i&gt;Bäume per Pouring erkennen&lt;/i&gt;) mit Standardwerten für Palmen, die sich selbst an die Plantage anpassen: Der &lt;b&gt;Kronenabstand&lt;/b&gt; &lt;i&gt;s&lt;/i&gt; wird aus dem Kronenhöhenmodell geschätzt, Glättung und Fenster richten sich nach ihm, die Maxima einer Krone (Wedelbögen, eine flache Spitze, ein Speer) werden zusammengeführt, wenn ihre Vereinigung rund ist, und &lt;b&gt;Blob-Marker&lt;/b&gt; halten sich berührende Kronen auseinander. Die Positionen werden auf der Oberfläche (Kronenhöhe plus Gelände) bestimmt, sodass ein Hang sie nicht hangabwärts zieht.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;Die Punktwolken bleiben im Arbeitsspeicher; der Fortschritt zeigt den aktuellen Schritt, und Abbrechen stoppt innerhalb eines Sekundenbruchteils, ohne etwas zu schreiben.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Eingabe-Punktwolke&lt;/dt&gt;&lt;dd&gt;Eine .las/.laz-Datei in einem projizierten KBS (Meter), klassifiziert oder nicht.&lt;/dd&gt;&lt;dt&gt;Auflösung (m, Standard 0.25)&lt;/dt&gt;&lt;dd&gt;Zellengröße des Kronenhöhenmodells.&lt;/dd&gt;&lt;dt&gt;Voxelgröße (m, Standard 0.1; 0 = aus)&lt;/dt&gt;&lt;dd&gt;Die Punktwolke wird zuerst auf einen Punkt je Voxel ausgedünnt, wie in der Studie: eine gleichmäßige Dichte und schnellere Schritte, bei einem um höchstens wenige Zentimeter niedrigeren Kronendach.&lt;/dd&gt;&lt;dt&gt;Boden (GROUND_METHOD; Standard 0, Tuchsimulation)&lt;/dt&gt;&lt;dd&gt;Wenn die Punktwolke keine Bodenklasse hat und kein Modell angegeben ist: 0, die Tuchsimulation der Studie (Tuch von 2 m, Szene Relief, Klassifizierungsschwellenwert 0.3 m); 1, der adaptive Filter von &lt;i&gt;Boden klassifizieren (adaptiv)&lt;/i&gt;, der Hängen und Terrassen folgt. Das Tuch hängt unter Hängen von 15-25° durch, was TERRAIN_CHECK für die Höhen korrigiert; der adaptive Filter hielt in einer von 144 unklassifizierten erzeugten Plantagen ein geschlossenes Kronendach ineinandergreifender Kronen für Boden.&lt;/dd&gt;&lt;dt&gt;Gelände des Tuchs für die Höhen prüfen (TERRAIN_CHECK; erweitert, Standard an)&lt;/dt&gt;&lt;dd&gt;Mit der Tuchsimulation (GROUND_METHOD 0 auf einer Punktwolke ohne Bodenpunkte) werden die Palmen auf den Kronenhöhen des Tuchs gefunden, ihre Höhen und das geschriebene Kronenhöhenmodell aber gegen das Gelände des Tuchs gemessen, angehoben, wo ein geprüftes Gelände 0.3 m oder mehr darüber liegt (ab 1 m ganz). Das geprüfte Gelände sind die Bodenpunkte des Tuchs und die des adaptiven Filters, die zu ihnen passen: ein Bodenpunkt des adaptiven Filters bleibt, wenn er höchstens 0.5 m + 0.8 × seinen Abstand über dem Boden des Tuchs in der Nähe liegt (auf einem Raster von 1-m-Zellen, bis 10 Zellen): so steil darf Gelände ansteigen, Kronen steigen schneller. Eine Spitze, deren Höhe über dem geprüften Gelände unter der Mindesthöhe liegt, entfällt (kahler Boden unter einem durchhängenden Tuch). Auf 144 unklassifizierten erzeugten Plantagen, auf denen kein Wert gewählt wurde, fiel der schlechteste mittlere Höhenfehler einer Szene von 14.7 m auf 0.73 m (Median 0.36 m auf 0.18 m); die Positionen sind dieselben, die Kartiergenauigkeit stieg in 37 Szenen und fiel in keiner; die Kette braucht 1.2- bis 1.6-mal so lange (mehr bei höheren Dichten). Das Protokoll nennt, auf welchem Anteil der Fläche das Tuch mehr als 1 m unter dem geprüften Gelände lag. Aus: allein das Gelände des Tuchs, wie in der Studie.&lt;/dd&gt;&lt;dt&gt;Modell (optional)&lt;/dt&gt;&lt;dd&gt;Ein trainierter Multiskalen-Klassifikator (.json, aus &lt;i&gt;Multiskalen-Punktklassifikator trainieren&lt;/i&gt;). Leer: keine Klassifizierung; jede Vegetation über der Mindesthöhe kann ein Baum werden.&lt;/dd&gt;&lt;dt&gt;Palmenklassen und Bodenklassen des Klassifikators (PALM_CLASSES, GROUND_CLASSES; erweitert, Standard &quot;5&quot; und &quot;2&quot;)&lt;/dt&gt;&lt;dd&gt;Welche Klassencodes der Labels des Modells Palmen sind (nur sie bilden die Oberfläche des Kronendachs) und welche Boden (das Gelände); kommagetrennte Listen. Setzen Sie sie, wenn das Modell mit anderen Codes trainiert wurde, zum Beispiel PALM_CLASSES=3 für ein Modell, das auf &quot;1,2,3&quot; mit den Palmen in Klasse 3 trainiert wurde. Ohne Modell gibt GROUND_CLASSES an, welche vorhandenen Klassen der Punktwolke Boden sind.&lt;/dd&gt;&lt;dt&gt;Gauß-Glättungsfenster (m, Standard 0 = automatisch)&lt;/dt&gt;&lt;dd&gt;Das Kronenhöhenmodell wird mit einem Gauß-Filter geglättet, dessen Fenster von so vielen Metern ±3 Sigma umfasst: &lt;b&gt;Sigma = Fenster / 6&lt;/b&gt;, gleich bei jeder Auflösung. &lt;b&gt;0 (Standard): automatisch&lt;/b&gt;, Sigma = SMOOTHING_SCALE (0.12) mal der Kronenabstand, z. B. 0.9 m für Palmen im Abstand von 8 m, oder der Maßstab, den SMOOTHING_CHOICES wählt (unten); das verwendete Fenster wird ausgegeben (SMOOTHING_USED, m). Eine Zahl legt es fest (5 m, Sigma 0.83 m, ist die Palmeneinstellung der Studie von 20 px bei 0.25 m); ein Fenster von höchstens einer Zelle = keine Glättung. Die Glättung entfernt die kleinen Maxima der Wedel; zu starke Glättung verschmilzt benachbarte Palmen.&lt;/dd&gt;&lt;dt&gt;Minimale Baumhöhe (m, Standard 3.5)&lt;/dt&gt;&lt;dd&gt;Niedrigere Maxima sind keine Bäume, und Kronen enden auf dieser Höhe, außer den niedrigen Kronen von LOW_TOP_DEPTH (unten).&lt;/dd&gt;&lt;dt&gt;Maximaler Kronenradius (m, Standard 7; 0 = automatisch)&lt;/dt&gt;&lt;dd&gt;Längster Strahl; begrenzt eine Krone. 0: der Kronenabstand, mindestens 3 m.&lt;/dd&gt;&lt;dt&gt;Anzahl der Strahlen (Standard 32)&lt;/dt&gt;&lt;dd&gt;Eckpunkte jedes Kronenpolygons (ein Strahl alle 11.25°).&lt;/dd&gt;&lt;dt&gt;Radius des Spitzenfensters (m, Standard 1.75, erweitert)&lt;/dt&gt;&lt;dd&gt;Ein festes Spitzenfenster, nur verwendet, wenn TOP_WINDOW 0 ist: Eine Baumspitze muss die höchste geglättete Zelle innerhalb dieses Radius sein. 0 = aus.&lt;/dd&gt;&lt;dt&gt;Minimale Prominenz einer Baumspitze (m, Standard 0.03, erweitert)&lt;/dt&gt;&lt;dd&gt;Eine Baumspitze muss sich um so viel über den Sattel zu jeder höheren benachbarten Krone erheben (0.03 m: nur Rundungsrauschen; die Formregel unten führt die Wedelbögen einer Krone zusammen).&lt;/dd&gt;&lt;dt&gt;Zusammenführungsabstand / -prominenz (MERGE_DISTANCE, MERGE_PROMINENCE; m, Standard 0 = aus / 2, erweitert)&lt;/dt&gt;&lt;dd&gt;Baumspitzen, die näher als dieser Abstand an einer höheren Spitze liegen, bilden eine Krone, außer der Sattel zwischen ihnen ist tiefer als die Prominenz (die frühere Palmenregel, 4 m; durch die Formregel ersetzt).&lt;/dd&gt;&lt;dt&gt;Spitzentiefe (TOP_DEPTH; m, Standard 0.75, erweitert)&lt;/dt&gt;&lt;dd&gt;Die Baumposition ist der Schwerpunkt der Kronenzellen innerhalb dieser Höhe unter der Spitze auf der geglätteten Oberfläche, die mit der höchsten zusammenhängen (die Mitte des Wedelkranzes einer Palme statt eines einzelnen Wedels; zwei Spitzen in einer Krone setzen den Baum nicht zwischen sie); 0 = die höchste Zelle.&lt;/dd&gt;&lt;dt&gt;Strahlenbasierte Kronenkorrektur (Standard an) und ihre Schwellenwerte (SADDLE_RISE, RADIUS_TOLERANCE, MIN_BORDER_ANGLE; erweitert)&lt;/dt&gt;&lt;dd&gt;Von jeder Baumspitze laufen &lt;i&gt;N&lt;/i&gt; Strahlen nach außen, bis sie das Segment des Baums verlassen, den maximalen Radius erreichen oder einen Sattel überqueren (die geglättete Höhe steigt wieder um mehr als &lt;b&gt;0.5 m&lt;/b&gt; an: Ein Übergreifen in die nächste Krone wird dort abgeschnitten). Ein Randpunkt wird dann auf den Medianradius seiner vier Nachbarstrahlen zurückgesetzt, wenn er um mehr als &lt;b&gt;35 %&lt;/b&gt; (0.35) des Medianradius des Baums sowohl von seinen Nachbarn als auch von diesem Median abweicht oder wenn der Winkel an ihm zwischen seinen benachbarten Randpunkten spitzer als &lt;b&gt;60°&lt;/b&gt; ist. Die korrigierten Randpunkte bilden das Kronenpolygon.&lt;/dd&gt;&lt;dt&gt;Kronenmaßstab (SMOOTHING_SCALE, DEFAULT_SPACING; erweitert, Standard 0.12 und 9 m)&lt;/dt&gt;&lt;dd&gt;Der Kronenabstand &lt;i&gt;s&lt;/i&gt; wird aus dem Kronenhöhenmodell geschätzt: der Abstand sqrt(Kronendachfläche / Anzahl der Maxima) der Maxima des mit einem Sigma von 0.18 &lt;i&gt;s&lt;/i&gt; geglätteten Modells (ein Fixpunkt), abgeglichen mit der Anzahl der Blobs (MARKER_SCALE) und mindestens 0.9 mal der mittlere Abstand benachbarter Maxima (wo zwischen den Kronen Boden zu sehen ist), sowie die Art, wie er mit der Palmenhöhe wächst, &lt;i&gt;s(h)&lt;/i&gt;. Wo das Kronendach ein Pflanzraster zeigt (Spitzen seiner Autokorrelation), wird &lt;i&gt;s&lt;/i&gt; auf die Quadratwurzel der Rasterfläche je Palme angehoben, wenn diese größer ist, damit junge Palmen und in mehrere Maxima zerfallende Kronen ihn nicht verkleinern; das Protokoll meldet das Raster. Wo nahe &lt;i&gt;s&lt;/i&gt; kein Raster gefunden wird (die einzelnen Wedel junger Palmen ergeben auf einem 9-m-Raster einen ersten Abstand von 2-3 m), wird das Raster ab dem 2- und 4-Fachen von &lt;i&gt;s&lt;/i&gt; erneut gesucht und verwendet, wenn sein kürzester Rastervektor mehr als 2.5 &lt;i&gt;s&lt;/i&gt; beträgt und etwa ein Kronen-Blob in seinem Maßstab je Rasterposition liegt. Das automatische Glättungs-Sigma ist SMOOTHING_SCALE mal &lt;i&gt;s&lt;/i&gt;. Bei weniger als 12 Maxima (wenige Palmen) wird DEFAULT_SPACING (m, ein üblicher Pflanzabstand) angenommen.&lt;/dd&gt;&lt;dt&gt;Glättungsauswahl (SMOOTHING_CHOICES; erweitert, Standard 0.09, 0.1, 0.11, 0.12)&lt;/dt&gt;&lt;dd&gt;Bei automatischer Glättung (ein Fenster von 0) werden die Palmen bei SMOOTHING_SCALE und bei jedem dieser Sigmas (Anteile des Kronenabstands &lt;i&gt;s&lt;/i&gt;) gesucht, und ein anderer Maßstab ersetzt SMOOTHING_SCALE, wenn seine Palmen das Kronendach mit mindestens 20 % weniger Fehlstellen abdecken: Kronendach weiter als 0.7 &lt;i&gt;s&lt;/i&gt; von jeder Palme (dort fehlt eine Palme) und Palmen näher als 0.5 &lt;i&gt;s&lt;/i&gt; an einer anderen (eine zweigeteilte Krone, halb gezählt). Referenzbäume sind nicht nötig. Kronen, die viel breiter als ihr Abstand sind, brauchen weniger Glättung als gemischte Bestände, und kein einzelner Maßstab passt zu jeder Plantage: auf 240 neuen Validierungsszenen hob die Auswahl 10 an und senkte keine. Das Protokoll nennt den gewählten Maßstab. Leer: SMOOTHING_SCALE allein. Jeder Maßstab findet die Spitzen seiner Palmen einmal mehr (die Kronen werden nur für den behaltenen Maßstab gezeichnet): das 2.0- bis 2.5-Fache der Erkennungszeit, etwa ein Zehntel der Zeit der Inventur (9-16 %) bei einer unklassifizierten Punktwolke (docs/benchmarks.md).&lt;/dd&gt;&lt;dt&gt;Spitzenfenster als Anteil des Kronenabstands (TOP_WINDOW; erweitert, Standard 0.25)&lt;/dt&gt;&lt;dd&gt;Eine Baumspitze muss die höchste geglättete Zelle innerhalb von TOP_WINDOW mal &lt;i&gt;s(h)&lt;/i&gt; auf ihrer Höhe sein. 0: den festen Radius verwenden.&lt;/dd&gt;&lt;dt&gt;Formbasierte Zusammenführung (SHAPE_MERGE, MAX_ELONGATION, SHAPE_MERGE_PROMINENCE; erweitert, Standard 1.4, 1.5 und 2 m)&lt;/dt&gt;&lt;dd&gt;Eine Baumspitze, die weniger als SHAPE_MERGE_PROMINENCE (m) über dem Sattel zu einem höheren Nachbarn liegt, schließt sich diesem an, wenn ihre Vereinigung noch wie eine einzige Krone aussieht: höchstens SHAPE_MERGE mal &lt;i&gt;s(h)&lt;/i&gt;² Fläche und höchstens MAX_ELONGATION gestreckt (die Quadratwurzel des Verhältnisses ihrer zweiten Momente). Die Wedelbögen einer Palme sind Sektoren einer runden Krone; zwei Nachbarn sind ein gestrecktes Paar. 0 = aus.&lt;/dd&gt;&lt;dt&gt;Fragmente (FRAGMENT_AREA, FRAGMENT_DISTANCE; erweitert, Standard 0.35 und 0.6)&lt;/dt&gt;&lt;dd&gt;Eine Krone, die kleiner als FRAGMENT_AREA mal &lt;i&gt;s&lt;/i&gt;² ist und deren Spitze innerhalb von FRAGMENT_DISTANCE mal &lt;i&gt;s&lt;/i&gt; von der Spitze einer höheren, größeren Krone liegt, schließt sich dieser an (die Wedel einer niedrigen Palme, die rund um eine Mitte unterhalb der Mindesthöhe über diese hinausragen). 0 = aus.&lt;/dd&gt;&lt;dt&gt;Blob-Marker (MARKER_SCALE; erweitert, Standard 0.28)&lt;/dt&gt;&lt;dd&gt;Die Maxima des skalennormierten Laplacian of Gaussian des Kronenhöhenmodells bei Sigma = MARKER_SCALE mal &lt;i&gt;s&lt;/i&gt; (etwa der Kronenradius geteilt durch die Quadratwurzel aus 2) markieren Kronen: Ein solcher Blob umfasst eine ganze Krone, einschließlich Wedelbögen um eine zentrale Mulde oder eines schmalen Speers an der Spitze. Zwei Gruppen, die jeweils einen Marker enthalten, werden nie zusammengeführt (weder per Spitzenfenster noch per Prominenz oder Form; nur MIN_TOP_DISTANCE unten hebt das auf), sodass sich berührende Kronen getrennt bleiben und eine junge Palme am Wedelrand eines höheren Nachbarn ihre Spitze behält; wo Kronen ineinandergreifen, verschwinden die geglätteten Maxima schneller als die Kronen, und der Abstand wird aus der Anzahl der Blobs abgeleitet, wenn er damit um 13-30 % kleiner ausfällt. 0 = aus.&lt;/dd&gt;&lt;dt&gt;Nächste Spitzen zweier Bäume (MIN_TOP_DISTANCE; erweitert, Standard 0.35)&lt;/dt&gt;&lt;dd&gt;Zwei Spitzen, die näher als MIN_TOP_DISTANCE mal &lt;i&gt;s(h)&lt;/i&gt; auf der Höhe der niedrigeren beieinander liegen, sind eine Palme, die niedrigere schließt sich der höheren an, auch wenn jede einen Blob-Marker enthält: Eine breite Krone kann zwei Blobs im Abstand von 2-3 m ergeben, während auf den Abstimmungsplantagen keine zwei benachbarten Palmen näher als 0.42 &lt;i&gt;s(h)&lt;/i&gt; beieinander standen. 0 = aus.&lt;/dd&gt;&lt;dt&gt;Marker ohne Spitze (ORPHAN_DISTANCE, ORPHAN_DROP; erweitert, Standard 0.6 und 1 m)&lt;/dt&gt;&lt;dd&gt;Ein Blob-Marker, der weiter als ORPHAN_DISTANCE mal &lt;i&gt;s&lt;/i&gt; von jeder Spitze entfernt liegt und wo das geglättete Kronenhöhenmodell mehr als ORPHAN_DROP (m) unter der Spitze des Kronensegments liegt, das ihn enthält, wird zu einer eigenen Palme, und dieses Segment wird nach dem Abstand zwischen seinen Spitzen aufgeteilt: Eine Palme zwischen höheren Nachbarn, deren geglättete Oberfläche bis zur Spitze eines Nachbarn ansteigt, hat keine eigene Spitze. Eine solche Palme wird an ihren Marker gesetzt, der hangabwärts ihrer Spitze liegt (im Median 0.5-0.6 m, beim 90. Perzentil 1-1.3 m), und ihre Krone wird auf der Seite des höheren Nachbarn verkürzt. Auf den Validierungsplantagen senkte das die Auslassungen von 78 auf 59 und fügte eine Fehlerkennung hinzu. 0 = aus.&lt;/dd&gt;&lt;dt&gt;Niedrige Kronen (LOW_TOP_DEPTH; erweitert, Standard 0.5 m)&lt;/dt&gt;&lt;dd&gt;Die Glättung senkt den Gipfel einer kleinen Krone, sodass eine junge Palme, deren Spitze die Mindesthöhe erreicht, keine geglättete Zelle darüber haben und fehlen kann. Ein zweiter Pouring-Durchgang ab MIN_HEIGHT minus LOW_TOP_DEPTH fügt jede seiner Spitzen hinzu, die außerhalb aller bereits gefundenen Kronen liegt, mit ihrem Teil des zweiten Segments, wenn die ungeglättete Kronenhöhe dort MIN_HEIGHT erreicht. Die bereits gefundenen Kronen bleiben, wie sie sind. 0 = aus.&lt;/dd&gt;&lt;dt&gt;Lückenspitzen (GAP_DISTANCE; erweitert, Standard 0.7)&lt;/dt&gt;&lt;dd&gt;Nachdem die Palmen gefunden (und die Glättung gewählt) sind, erhält jede zusammenhängende Fläche Kronendach über der Mindesthöhe, die weiter als GAP_DISTANCE mal &lt;i&gt;s&lt;/i&gt; von jeder Palme entfernt liegt und mindestens 0.02 &lt;i&gt;s&lt;/i&gt;² groß ist, eine Palme an ihrer höchsten Zelle (auf dem mit einem Sigma von 0.03 &lt;i&gt;s&lt;/i&gt; geglätteten Kronenhöhenmodell), wenn innerhalb von 0.2 &lt;i&gt;s&lt;/i&gt; nichts höher ist und sie 0.5 &lt;i&gt;s&lt;/i&gt; innerhalb des Rasters liegt: eine niedrige Palme neben mehrere Meter höheren Palmen, deren Spitze die Glättung und die Blob-Marker verlieren. Sie wird in die Mitte der Zellen innerhalb von 0.35 &lt;i&gt;s&lt;/i&gt; und bis 1.5 m unter ihrer Spitze (keine höher) gesetzt und teilt sich das Kronensegment, das sie enthält, nach Abstand. Bei 0.7 sind es die Lücken, die SMOOTHING_CHOICES zählt. Es braucht einen aus 12 oder mehr Maxima geschätzten Kronenabstand. Auf den 1075 Abstimmungsszenen hob es 59 an und senkte 3 (um höchstens 0.012), auf 192 neuen hob es 15 an und senkte keine; das Protokoll nennt, wie viele Palmen es hinzugefügt hat. 0 = aus.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Palmen&lt;/b&gt; (Punkte) mit tree_id, height (höchste Kronenhöhe innerhalb der Krone, m), crown_area (m²), crown_diameter (m) und rays_corrected; optional die &lt;b&gt;Kronen&lt;/b&gt; (Polygone) und das &lt;b&gt;Kronenhöhenmodell&lt;/b&gt;. &lt;i&gt;GROUND_SOURCE&lt;/i&gt; gibt an, woher der Boden stammt (classes, csf oder model); &lt;i&gt;TREE_COUNT&lt;/i&gt; ist die Anzahl der Palmen; &lt;i&gt;SMOOTHING_USED&lt;/i&gt; das verwendete Gauß-Glättungsfenster (m).&lt;/p&gt;&lt;h3&gt;Genauigkeit&lt;/h3&gt;&lt;p&gt;Auf 240 erzeugten Plantagen, auf denen kein Standardwert gewählt wurde (16 Arten: Kronenformen, sich berührende und getrennte Kronen, Neigung, Hänge, Unterwuchs, Lücken, Löcher, Blöcke; 30-1000 Punkte/m²), liegt die Kartiergenauigkeit gegen alle Bäume in der mittleren Szene bei 1.0 und in der schlechtesten bei 0.97 (eine Plantage mit Laubbäumen); jede Szene erreicht 0.95. Frühere Sätze solcher Szenen fielen auf 0.79-0.82, wo Kronen von 9-11 m beim 1.33-Fachen ihres Abstands ineinandergreifen. Mittlerer Lagefehler (Median) 0.15 m, Höhenfehler 0.14 m. Die Palmenwerte sind nicht für Wälder gedacht: verwenden Sie dort grove:pouringtrees. Siehe docs/accuracy.md.&lt;/p&gt;&lt;p&gt;Literatur: Kattenborn, T., Sperlich, M., Bataua, K. &amp; Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>PalmInventoryTilesAlgorithm</name>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="62"/>
        <source>Resolution (m)</source>
        <translation>Auflösung (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="64"/>
        <source>Voxel size (m, 0 = off)</source>
        <translation>Voxelgröße (m, 0 = aus)</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="65"/>
        <source>Trained point classifier</source>
        <translation>Trainierter Punktklassifikator</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="68"/>
        <source>Palm classes of the classifier</source>
        <translation>Palmenklassen des Klassifikators</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="70"/>
        <source>Ground classes</source>
        <translation>Bodenklassen</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="72"/>
        <source>Ground (when a tile has no ground class)</source>
        <translation>Boden (wenn eine Kachel keine Bodenklasse hat)</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="135"/>
        <source>Palms</source>
        <translation>Palmen</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="138"/>
        <source>Crowns</source>
        <translation>Kronen</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="83"/>
        <source>Canopy height mosaic</source>
        <translation>Mosaik der Kronenhöhe</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="85"/>
        <source>Number of palms</source>
        <translation>Anzahl der Palmen</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="101"/>
        <source>The model file &apos;{0}&apos; does not exist.</source>
        <translation>Die Modelldatei '{0}' existiert nicht.</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="106"/>
        <source>Ground, canopy height and pouring in tiles</source>
        <translation>Boden, Kronenhöhe und Pouring in Kacheln</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="113"/>
        <source>Crown spacing estimated on the fullest tile and used by every tile: {0:.2f} m.</source>
        <translation>Kronenabstand, auf der Kachel mit den meisten Punkten geschätzt und für jede Kachel verwendet: {0:.2f} m.</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="117"/>
        <source>{0} tiles, {1} points; ground from {2}; {3} palms.</source>
        <translation>{0} Kacheln, {1} Punkte; Boden aus {2}; {3} Palmen.</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="120"/>
        <source>The tiles took their ground from different sources ({0}): some files have ground points (class 2) and others not. Classify the ground of every file the same way first for an even result.</source>
        <translation>Die Kacheln haben ihren Boden aus verschiedenen Quellen bezogen ({0}): Einige Dateien haben Bodenpunkte (Klasse 2), andere nicht. Klassifizieren Sie zuerst den Boden aller Dateien auf dieselbe Weise, um ein einheitliches Ergebnis zu erhalten.</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="125"/>
        <source>No tree top reaches the minimum height of {0:g} m: the outputs are empty. Lower MIN_HEIGHT or check the clouds&apos; ground classification.</source>
        <translation>Keine Baumspitze erreicht die Mindesthöhe von {0:g} m: Die Ausgaben sind leer. Verringern Sie MIN_HEIGHT oder prüfen Sie die Bodenklassifizierung der Punktwolken.</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="130"/>
        <source>Writing the trees</source>
        <translation>Schreibe die Bäume</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="141"/>
        <source>Canopy height</source>
        <translation>Kronenhöhe</translation>
    </message>
    <message>
        <location filename="../algorithms/palm_inventory_tiles.py" line="154"/>
        <source>The tree output could not be created. Check its file name and format.</source>
        <translation>Die Baumausgabe konnte nicht erstellt werden. Prüfen Sie Dateiname und Format.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="219"/>
        <source>Palm inventory in tiles (large areas)</source>
        <translation>Palmeninventur in Kacheln (große Gebiete)</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="220"/>
        <source>&lt;p&gt;The palm inventory of &lt;i&gt;Palm inventory from a UAV point cloud&lt;/i&gt; over a whole estate, tile by tile with buffers, in parallel on Dask. A palm belongs to the tile whose core holds its top, and that tile keeps its whole crown (the buffer holds the rest of it), so every palm is counted once, with ids unique across the estate (numbered tile by tile, north to south, west to east).&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Point clouds (INPUT)&lt;/dt&gt;&lt;dd&gt;A folder of .las/.laz files or several files in one projected CRS; see grove:csfgroundtiles. Classify the ground of all files the same way (or of none): a tile uses the class-2 points when it has them and a cloth simulation otherwise.&lt;/dd&gt;&lt;dt&gt;Resolution (m, default 0.25), Gaussian smoothing window (m, default 0 = automatic), Minimum tree height (m, default 3.5), Voxel size (m, default 0.1; 0 = off)&lt;/dt&gt;&lt;dd&gt;As in grove:palminventory. With automatic values the crown scale (the crown spacing and how it grows with the palm height) is estimated once, on the tile with the most points, before the other tiles&apos; palms (the other workers compute those tiles&apos; canopy height models meanwhile), and every tile uses it: the smoothing and the windows are then the same on both sides of every seam. The log gives the spacing. An estate whose blocks differ much in age is better run block by block.&lt;/dd&gt;&lt;dt&gt;Ground (GROUND_METHOD, default 0 = cloth simulation), Check the cloth&apos;s terrain for the heights (TERRAIN_CHECK; advanced, default on)&lt;/dt&gt;&lt;dd&gt;As in grove:palminventory, for the tiles without ground points.&lt;/dd&gt;&lt;dt&gt;Model (trained point classifier, optional)&lt;/dt&gt;&lt;dd&gt;As in grove:palminventory; every worker reads it.&lt;/dd&gt;&lt;dt&gt;Palm classes and ground classes of the classifier (PALM_CLASSES, GROUND_CLASSES; advanced, default &quot;5&quot; and &quot;2&quot;)&lt;/dt&gt;&lt;dd&gt;As in grove:palminventory.&lt;/dd&gt;&lt;dt&gt;Maximum crown radius (m, default 7), Number of rays (default 32), Top window radius (TOP_RADIUS; m, default 1.75), Minimum prominence of a top (MIN_PROMINENCE; m, default 0.03), Merge distance / prominence (MERGE_DISTANCE, MERGE_PROMINENCE; m, default 0 = off / 2), Top depth (TOP_DEPTH; m, default 0.75), Ray-based crown correction (default on) and its thresholds (SADDLE_RISE default 0.5 m, RADIUS_TOLERANCE default 0.35, MIN_BORDER_ANGLE default 60 degrees), the crown scale (SMOOTHING_SCALE default 0.12, DEFAULT_SPACING default 9 m, TOP_WINDOW default 0.25), smoothing choices (SMOOTHING_CHOICES default 0.09, 0.1, 0.11, 0.12; the estate&apos;s fullest tile chooses, for every tile), shape merging (SHAPE_MERGE default 1.4, MAX_ELONGATION default 1.5, SHAPE_MERGE_PROMINENCE default 2 m), fragments (FRAGMENT_AREA default 0.35, FRAGMENT_DISTANCE default 0.6), blob markers (MARKER_SCALE default 0.28), the closest tops of two trees (MIN_TOP_DISTANCE default 0.35), markers without a top (ORPHAN_DISTANCE default 0.6, ORPHAN_DROP default 1 m), low crowns (LOW_TOP_DEPTH default 0.5 m) and gap tops (GAP_DISTANCE default 0.7; advanced)&lt;/dt&gt;&lt;dd&gt;As in grove:palminventory; the log counts the gap tops of the tiles&apos; cores.&lt;/dd&gt;&lt;dt&gt;Tile size (TILE_SIZE; m, default 0 = automatic)&lt;/dt&gt;&lt;dd&gt;Snapped to a multiple of the resolution and the voxel size, so that the tiles&apos; canopy height models lie on one grid. 0 chooses the largest tile whose buffered points and cells need about 2 GiB of memory; a tile size whose estimate exceeds a worker&apos;s memory is refused before any work.&lt;/dd&gt;&lt;dt&gt;Buffer around each tile (BUFFER; m, default 30)&lt;/dt&gt;&lt;dd&gt;Points this far around a tile are read with it but not kept: the largest crown reaching out of the tile (twice the maximum crown radius, 14 m), half the smoothing window (2.5 m for a 5 m window) and the top window, and the cloth simulation&apos;s edge effects when the ground is not classified (20 m or more). A buffer below what the parameters need is warned about.&lt;/dd&gt;&lt;dt&gt;Workers (WORKERS, default 0 = one per core), Dask scheduler address (SCHEDULER, optional, default empty)&lt;/dt&gt;&lt;dd&gt;As in grove:csfgroundtiles.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Palms&lt;/b&gt; (points, one layer for the whole estate, e.g. a GeoPackage) with tree_id, height, crown_area, crown_diameter and rays_corrected, as grove:palminventory; optionally the &lt;b&gt;crowns&lt;/b&gt; (polygons, each whole).&lt;/li&gt;&lt;li&gt;&lt;b&gt;Canopy height mosaic&lt;/b&gt; (optional): a .vrt of the per-tile GeoTIFFs in chm/, or one tiled, compressed GeoTIFF.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Output folder&lt;/b&gt; (OUTPUT_FOLDER): the trees and CHM of each tile; resumable as in grove:csfgroundtiles.&lt;/li&gt;&lt;li&gt;TILES (number of tiles), POINTS (number of points) and TREE_COUNT (number of palms).&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Reference: Kattenborn, T., Sperlich, M., Bataua, K. &amp; Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144; tiles with buffers after Roussel, J.-R. et al. (2020), lidR: An R package for analysis of Airborne Laser Scanning (ALS) data, Remote Sensing of Environment 251, 112061.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Die Palmeninventur von &lt;i&gt;Palmeninventur aus einer UAV-Punktwolke&lt;/i&gt; über einen ganzen Betrieb, Kachel für Kachel mit Puffern, parallel auf Dask. Eine Palme gehört zu der Kachel, deren Kern ihre Spitze enthält, und diese Kachel behält ihre ganze Krone (der Puffer enthält den Rest davon), sodass jede Palme genau einmal gezählt wird, mit im ganzen Betrieb eindeutigen IDs (Kachel für Kachel nummeriert, von Nord nach Süd, von West nach Ost).&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Punktwolken (INPUT)&lt;/dt&gt;&lt;dd&gt;Ein Ordner mit .las/.laz-Dateien oder mehrere Dateien in einem einzigen projizierten KBS; siehe grove:csfgroundtiles. Klassifizieren Sie den Boden aller Dateien auf dieselbe Weise (oder bei keiner): Eine Kachel verwendet die Punkte der Klasse 2, wenn sie welche hat, und sonst eine Tuchsimulation.&lt;/dd&gt;&lt;dt&gt;Auflösung (m, Standard 0.25), Gauß-Glättungsfenster (m, Standard 0 = automatisch), Minimale Baumhöhe (m, Standard 3.5), Voxelgröße (m, Standard 0.1; 0 = aus)&lt;/dt&gt;&lt;dd&gt;Wie in grove:palminventory. Bei automatischen Werten wird der Kronenmaßstab (der Kronenabstand und wie er mit der Palmenhöhe wächst) einmal auf der Kachel mit den meisten Punkten geschätzt, vor den Palmen der anderen Kacheln (deren Kronenhöhenmodelle die anderen Worker inzwischen berechnen), und jede Kachel verwendet ihn: Glättung und Fenster sind dann auf beiden Seiten jeder Naht gleich. Das Protokoll nennt den Abstand. Einen Betrieb, dessen Blöcke sich im Alter stark unterscheiden, verarbeiten Sie besser Block für Block.&lt;/dd&gt;&lt;dt&gt;Boden (GROUND_METHOD, Standard 0 = Tuchsimulation), Gelände des Tuchs für die Höhen prüfen (TERRAIN_CHECK; erweitert, Standard an)&lt;/dt&gt;&lt;dd&gt;Wie in grove:palminventory, für die Kacheln ohne Bodenpunkte.&lt;/dd&gt;&lt;dt&gt;Modell (trainierter Punktklassifikator, optional)&lt;/dt&gt;&lt;dd&gt;Wie in grove:palminventory; jeder Worker liest es.&lt;/dd&gt;&lt;dt&gt;Palmenklassen und Bodenklassen des Klassifikators (PALM_CLASSES, GROUND_CLASSES; erweitert, Standard &quot;5&quot; und &quot;2&quot;)&lt;/dt&gt;&lt;dd&gt;Wie in grove:palminventory.&lt;/dd&gt;&lt;dt&gt;Maximaler Kronenradius (m, Standard 7), Anzahl der Strahlen (Standard 32), Radius des Spitzenfensters (TOP_RADIUS; m, Standard 1.75), Minimale Prominenz einer Baumspitze (MIN_PROMINENCE; m, Standard 0.03), Zusammenführungsabstand / -prominenz (MERGE_DISTANCE, MERGE_PROMINENCE; m, Standard 0 = aus / 2), Spitzentiefe (TOP_DEPTH; m, Standard 0.75), Strahlenbasierte Kronenkorrektur (Standard an) und ihre Schwellenwerte (SADDLE_RISE Standard 0.5 m, RADIUS_TOLERANCE Standard 0.35, MIN_BORDER_ANGLE Standard 60 Grad), der Kronenmaßstab (SMOOTHING_SCALE Standard 0.12, DEFAULT_SPACING Standard 9 m, TOP_WINDOW Standard 0.25), Glättungsauswahl (SMOOTHING_CHOICES Standard 0.09, 0.1, 0.11, 0.12; die vollste Kachel des Anbaugebiets wählt für alle Kacheln), formbasierte Zusammenführung (SHAPE_MERGE Standard 1.4, MAX_ELONGATION Standard 1.5, SHAPE_MERGE_PROMINENCE Standard 2 m), Fragmente (FRAGMENT_AREA Standard 0.35, FRAGMENT_DISTANCE Standard 0.6), Blob-Marker (MARKER_SCALE Standard 0.28), die nächsten Spitzen zweier Bäume (MIN_TOP_DISTANCE Standard 0.35), Marker ohne Spitze (ORPHAN_DISTANCE Standard 0.6, ORPHAN_DROP Standard 1 m), niedrige Kronen (LOW_TOP_DEPTH Standard 0.5 m) und Lückenspitzen (GAP_DISTANCE Standard 0.7; erweitert)&lt;/dt&gt;&lt;dd&gt;Wie in grove:palminventory; das Protokoll zählt die Lückenspitzen der Kachelkerne.&lt;/dd&gt;&lt;dt&gt;Kachelgröße (TILE_SIZE; m, Standard 0 = automatisch)&lt;/dt&gt;&lt;dd&gt;Auf ein Vielfaches der Auflösung und der Voxelgröße gerundet, sodass die Kronenhöhenmodelle der Kacheln auf einem gemeinsamen Raster liegen. 0 wählt die größte Kachel, deren gepufferte Punkte und Zellen etwa 2 GiB Arbeitsspeicher benötigen; eine Kachelgröße, deren Schätzung den Arbeitsspeicher eines Workers übersteigt, wird vor Beginn der Arbeit abgelehnt.&lt;/dd&gt;&lt;dt&gt;Puffer um jede Kachel (BUFFER; m, Standard 30)&lt;/dt&gt;&lt;dd&gt;Punkte in diesem Abstand um eine Kachel werden mit ihr gelesen, aber nicht behalten: für die größte Krone, die aus der Kachel herausragt (der doppelte maximale Kronenradius, 14 m), das halbe Glättungsfenster (2.5 m bei einem Fenster von 5 m) und das Spitzenfenster sowie für die Randeffekte der Tuchsimulation, wenn der Boden nicht klassifiziert ist (20 m oder mehr). Bei einem Puffer unter dem, was die Parameter benötigen, wird gewarnt.&lt;/dd&gt;&lt;dt&gt;Worker-Prozesse (WORKERS, Standard 0 = einer je Kern), Adresse des Dask-Schedulers (SCHEDULER, optional, Standard leer)&lt;/dt&gt;&lt;dd&gt;Wie in grove:csfgroundtiles.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Palmen&lt;/b&gt; (Punkte, ein Layer für den ganzen Betrieb, z. B. ein GeoPackage) mit tree_id, height, crown_area, crown_diameter und rays_corrected, wie bei grove:palminventory; optional die &lt;b&gt;Kronen&lt;/b&gt; (Polygone, jede vollständig).&lt;/li&gt;&lt;li&gt;&lt;b&gt;Mosaik der Kronenhöhe&lt;/b&gt; (optional): ein .vrt der GeoTIFFs je Kachel in chm/ oder ein einziges gekacheltes, komprimiertes GeoTIFF.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Ausgabeordner&lt;/b&gt; (OUTPUT_FOLDER): die Bäume und das Kronenhöhenmodell jeder Kachel; fortsetzbar wie in grove:csfgroundtiles.&lt;/li&gt;&lt;li&gt;TILES (Anzahl der Kacheln), POINTS (Anzahl der Punkte) und TREE_COUNT (Anzahl der Palmen).&lt;/li&gt;&lt;/ul&gt;&lt;p&gt;Literatur: Kattenborn, T., Sperlich, M., Bataua, K. &amp; Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144; Kacheln mit Puffern nach Roussel, J.-R. et al. (2020), lidR: An R package for analysis of Airborne Laser Scanning (ALS) data, Remote Sensing of Environment 251, 112061.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>PouringTreesAlgorithm</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="223"/>
        <source>Detect trees by pouring (TreesVis)</source>
        <translation>Bäume per Pouring erkennen (TreesVis)</translation>
    </message>
    <message>
        <location filename="../algorithms/pouring_trees.py" line="34"/>
        <source>Canopy height model</source>
        <translation>Kronenhöhenmodell</translation>
    </message>
    <message>
        <location filename="../algorithms/pouring_trees.py" line="36"/>
        <source>Band</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location filename="../algorithms/pouring_trees.py" line="40"/>
        <source>Tree tops</source>
        <translation>Baumspitzen</translation>
    </message>
    <message>
        <location filename="../algorithms/pouring_trees.py" line="42"/>
        <source>Crowns</source>
        <translation>Kronen</translation>
    </message>
    <message>
        <location filename="../algorithms/pouring_trees.py" line="45"/>
        <source>Crown segments (raster of crown ids)</source>
        <translation>Kronensegmente (Raster der Kronen-IDs)</translation>
    </message>
    <message>
        <location filename="../algorithms/pouring_trees.py" line="48"/>
        <source>Number of trees</source>
        <translation>Anzahl der Bäume</translation>
    </message>
    <message>
        <location filename="../algorithms/pouring_trees.py" line="76"/>
        <source>No tree top reaches the minimum height of {0:g} m: the outputs are empty. Lower MIN_HEIGHT or check that the raster holds heights above ground in metres.</source>
        <translation>Keine Baumspitze erreicht die Mindesthöhe von {0:g} m: Die Ausgaben sind leer. Verringern Sie MIN_HEIGHT oder prüfen Sie, ob das Raster Höhen über Grund in Metern enthält.</translation>
    </message>
    <message>
        <location filename="../algorithms/pouring_trees.py" line="81"/>
        <source>{0} trees; {1} maxima merged into higher crowns; {2:.1f} % of the rays corrected.</source>
        <translation>{0} Bäume; {1} Maxima mit höheren Kronen zusammengeführt; {2:.1f} % der Strahlen korrigiert.</translation>
    </message>
    <message>
        <location filename="../algorithms/pouring_trees.py" line="58"/>
        <source>The canopy height model could not be opened. Choose a raster layer, for example the output of &apos;Canopy height model&apos;.</source>
        <translation>Das Kronenhöhenmodell konnte nicht geöffnet werden. Wählen Sie einen Rasterlayer, zum Beispiel die Ausgabe von 'Kronenhöhenmodell'.</translation>
    </message>
    <message>
        <location filename="../algorithms/pouring_trees.py" line="68"/>
        <source>canopy height model</source>
        <translation>Kronenhöhenmodell</translation>
    </message>
    <message>
        <location filename="../algorithms/pouring_trees.py" line="49"/>
        <source>Gaussian smoothing window used (m)</source>
        <translation>Verwendetes Gauß-Glättungsfenster (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/pouring_trees.py" line="71"/>
        <source>CHM: {0} x {1} cells; Gaussian window {2:.2f} m (sigma {3:.2f} m).</source>
        <translation>Kronenhöhenmodell: {0} x {1} Zellen; Gauß-Fenster {2:.2f} m (Sigma {3:.2f} m).</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="224"/>
        <source>&lt;p&gt;Finds single trees on a canopy height model (CHM) with the &lt;b&gt;pouring&lt;/b&gt; algorithm of TreesVis and delineates their crowns with a &lt;b&gt;ray-based border correction&lt;/b&gt;, as used by Kattenborn et al. (2014) for palms:&lt;/p&gt;&lt;ol&gt;&lt;li&gt;the CHM is smoothed with a Gaussian (a fixed window, or one scaled to the &lt;b&gt;crown spacing&lt;/b&gt; estimated from the CHM itself);&lt;/li&gt;&lt;li&gt;every local maximum at or above the minimum height is a tree top (a plateau is one top); maxima that are not the highest within the top window, or that rise less than the minimum prominence above the saddle to a higher neighbour, join that neighbour (optionally also when their union is one round crown), but never when both hold a &lt;b&gt;blob marker&lt;/b&gt;;&lt;/li&gt;&lt;li&gt;each cell belongs to the top its steepest-ascent path reaches, the same as pouring water downhill from the tops until the surrounding minima: segments stop at minima, saddles and below the minimum height;&lt;/li&gt;&lt;li&gt;rays from each top to its segment border are corrected where their length or the angle between consecutive border points is implausible, and cut where they leak over a saddle into the next crown; the corrected border is the crown polygon.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;The defaults are generic (conifers and broadleaf trees): fixed windows, and blob markers scaled to the crown spacing estimated from the CHM. For palm plantations use &lt;i&gt;Palm inventory from a UAV point cloud&lt;/i&gt;, or set the palm values given below (the graphical model &lt;i&gt;Palm inventory (model)&lt;/i&gt; does).&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Canopy height model&lt;/dt&gt;&lt;dd&gt;A raster of heights above ground in metres (for example from &lt;i&gt;Canopy height model&lt;/i&gt;) in a projected CRS. Nodata cells are ignored.&lt;/dd&gt;&lt;dt&gt;Band (advanced, default 1)&lt;/dt&gt;&lt;dd&gt;The band holding the heights.&lt;/dd&gt;&lt;dt&gt;Gaussian smoothing window (m, default 2.75; 0 = automatic)&lt;/dt&gt;&lt;dd&gt;The canopy height model is smoothed with a Gaussian whose window of this many metres spans ±3 sigma: &lt;b&gt;sigma = window / 6&lt;/b&gt; (2.75 m: sigma 0.46 m, 11 px at 0.25 m), the same smoothing at every resolution. Smoothing removes the small maxima of branches and fronds; too much merges neighbouring trees. 2.75 m suits conifers and broadleaf trees with crowns of 2-8 m, on CHMs of 0.25-1 m cells (on the real plots at 1 m cells MA 0.26 / 0.69 on NEON / MixedConifer, where a window of 11 pixels, as this parameter was until 0.1.0, gave 0.11 / 0.24). &lt;b&gt;0 = automatic&lt;/b&gt;: sigma = SMOOTHING_SCALE times the crown spacing estimated from the CHM; a window of one cell or less = no smoothing. The window used is reported (SMOOTHING_USED, m).&lt;/dd&gt;&lt;dt&gt;Minimum tree height (m, default 3.5)&lt;/dt&gt;&lt;dd&gt;Lower maxima are no trees, and crowns stop at this height.&lt;/dd&gt;&lt;dt&gt;Maximum crown radius (m, default 7; 0 = automatic)&lt;/dt&gt;&lt;dd&gt;Longest ray; bounds a crown. 0: the crown spacing, at least 3 m.&lt;/dd&gt;&lt;dt&gt;Number of rays (default 32)&lt;/dt&gt;&lt;dd&gt;Vertices of each crown polygon (one ray every 11.25°).&lt;/dd&gt;&lt;dt&gt;Top window radius (m, default 1.75, advanced)&lt;/dt&gt;&lt;dd&gt;A top must be the highest smoothed cell within this radius (as a local-maximum filter); a lower maximum is poured into its neighbour. 0 = off. Not used when TOP_WINDOW is set.&lt;/dd&gt;&lt;dt&gt;Minimum prominence of a top (m, default 0.5, advanced)&lt;/dt&gt;&lt;dd&gt;A top must rise this much above the saddle to any higher neighbouring crown; lower bumps (and flat, equal-height plateaus) join the higher crown, so a flat top is one tree.&lt;/dd&gt;&lt;dt&gt;Merge distance / prominence (MERGE_DISTANCE, MERGE_PROMINENCE; m, default 0 = off / 2, advanced)&lt;/dt&gt;&lt;dd&gt;Tops closer than the distance to a higher top are one crown unless the saddle between them is deeper than the prominence.&lt;/dd&gt;&lt;dt&gt;Top depth (TOP_DEPTH; m, default 0.5, advanced)&lt;/dt&gt;&lt;dd&gt;The tree position is the centroid of the crown cells within this height below the smoothed top that connect to the highest one (the centre of a palm's ring of fronds rather than one frond; two tops in one crown do not put the tree between them); 0 = the highest cell.&lt;/dd&gt;&lt;dt&gt;Ray-based crown correction (default on) and its thresholds (SADDLE_RISE, RADIUS_TOLERANCE, MIN_BORDER_ANGLE; advanced)&lt;/dt&gt;&lt;dd&gt;From each top &lt;i&gt;N&lt;/i&gt; rays run outwards until they leave the tree's segment, reach the maximum radius, or cross a saddle (the smoothed height rises again by more than &lt;b&gt;0.5 m&lt;/b&gt;: a leak into the next crown is cut there). A border point is then reset to the median radius of its four neighbouring rays when it deviates by more than &lt;b&gt;35 %&lt;/b&gt; (0.35) of the tree's median radius both from its neighbours and from that median, or when the angle at it between its neighbouring border points is sharper than &lt;b&gt;60°&lt;/b&gt;. The corrected border points form the crown polygon.&lt;/dd&gt;&lt;dt&gt;Crown scale (SMOOTHING_SCALE, DEFAULT_SPACING; advanced, default 0.08 and 6 m)&lt;/dt&gt;&lt;dd&gt;Used by the blob markers (on by default) and whatever is automatic (a smoothing window of 0, TOP_WINDOW, SHAPE_MERGE, FRAGMENT_AREA, GAP_DISTANCE or a maximum crown radius of 0). The crown spacing &lt;i&gt;s&lt;/i&gt; is estimated from the CHM: the spacing sqrt(canopy area / number of maxima) of the maxima of the CHM smoothed with a sigma of 0.18 &lt;i&gt;s&lt;/i&gt; (a fixed point), at least 0.9 times the median distance between neighbouring maxima (or the square root of the area per tree of a planting grid, where the canopy shows one, also a grid far above the first spacing that the crown blobs confirm, as for young palms; see &lt;i&gt;Palm inventory&lt;/i&gt;), and how it grows with the tree height, &lt;i&gt;s(h)&lt;/i&gt;. The automatic smoothing sigma is SMOOTHING_SCALE times &lt;i&gt;s&lt;/i&gt; (0.08 by default; the palm inventory uses 0.12). A CHM with fewer than 12 maxima says nothing about the spacing: DEFAULT_SPACING (m) is assumed.&lt;/dd&gt;&lt;dt&gt;Smoothing choices (SMOOTHING_CHOICES; advanced, default empty)&lt;/dt&gt;&lt;dd&gt;With the automatic smoothing (a window of 0): further sigmas (fractions of the crown spacing, a comma list such as 0.09, 0.1, 0.11) at which the trees are also found; one replaces SMOOTHING_SCALE when its trees cover the canopy with at least 20 % fewer gaps and split crowns (see &lt;i&gt;Palm inventory&lt;/i&gt;, whose default this is). Empty: no choice. It was chosen on plantations; forests were not tuned for it.&lt;/dd&gt;&lt;dt&gt;Top window as a fraction of the crown spacing (TOP_WINDOW; advanced, default 0 = use the radius)&lt;/dt&gt;&lt;dd&gt;A top must be the highest smoothed cell within TOP_WINDOW times &lt;i&gt;s(h)&lt;/i&gt; at its height (as lidR's lmf(ws = f(h))); palms 0.25.&lt;/dd&gt;&lt;dt&gt;Shape merging (SHAPE_MERGE, MAX_ELONGATION, SHAPE_MERGE_PROMINENCE; advanced, default 0 = off, 1.5 and 2 m)&lt;/dt&gt;&lt;dd&gt;A top less than SHAPE_MERGE_PROMINENCE (m) above the saddle to a higher neighbour joins it when their union still looks like one crown: at most SHAPE_MERGE times &lt;i&gt;s(h)&lt;/i&gt;² in area and at most MAX_ELONGATION (the square root of the ratio of its second moments) elongated. The arches of one palm are sectors of a round crown; two neighbours are an elongated pair. Palms 1.4; it merges small conifers into their neighbours, so it is off by default.&lt;/dd&gt;&lt;dt&gt;Fragments (FRAGMENT_AREA, FRAGMENT_DISTANCE; advanced, default 0 = off and 0.5)&lt;/dt&gt;&lt;dd&gt;A crown smaller than FRAGMENT_AREA times &lt;i&gt;s&lt;/i&gt;² whose top lies within FRAGMENT_DISTANCE times &lt;i&gt;s&lt;/i&gt; of a higher, larger crown's top joins it (the fronds of a low palm that rise above the minimum height around a centre below it). Palms 0.35 and 0.6.&lt;/dd&gt;&lt;dt&gt;Blob markers (MARKER_SCALE; advanced, default 0.18; 0 = off)&lt;/dt&gt;&lt;dd&gt;The maxima of the scale-normalised Laplacian of Gaussian of the CHM at sigma = MARKER_SCALE times &lt;i&gt;s&lt;/i&gt; mark crowns: at about the crown radius over the square root of 2 such a blob holds a whole crown, arches round a central pit or a narrow spear on top included. No merge of two groups that each hold a marker is made (by the top window, the prominence or the shape; only MIN_TOP_DISTANCE overrides it), and where crowns interlock (the smoothed maxima then vanish faster than the crowns) the spacing is taken from the number of blobs when that is 13-30 % smaller. Palms 0.28. With the markers without a top (below) they find tall, narrow conifers that the top window merges with a neighbour: on the UAS clips of docs/accuracy.md the recall rose from 0.80 to 0.94 (lidR's lmf(ws = 3): 0.88), MixedConifer from 0.675 to 0.683 and the generated forests' median stand from 0.64 to 0.91; NEON fell from 0.278 to 0.272 (more detections of trees its boxes leave out). 0 = no markers (the defaults' results before them).&lt;/dd&gt;&lt;dt&gt;Closest tops of two trees (MIN_TOP_DISTANCE; advanced, default 0 = off)&lt;/dt&gt;&lt;dd&gt;Two tops closer than MIN_TOP_DISTANCE times &lt;i&gt;s(h)&lt;/i&gt; at the lower one's height are one tree, even when each holds a blob marker. Palms 0.35.&lt;/dd&gt;&lt;dt&gt;Markers without a top (ORPHAN_DISTANCE, ORPHAN_DROP; advanced, default 0.6 and 1 m; 0 = off)&lt;/dt&gt;&lt;dd&gt;With blob markers: a marker farther than ORPHAN_DISTANCE times &lt;i&gt;s&lt;/i&gt; from every top, where the smoothed CHM lies more than ORPHAN_DROP (m) below the top of the segment holding it, becomes a tree of its own (a lower crown on a taller neighbour's flank), placed at the marker. The same for palms.&lt;/dd&gt;&lt;dt&gt;Low crowns (LOW_TOP_DEPTH; advanced, default 0 = off)&lt;/dt&gt;&lt;dd&gt;A second pour from MIN_HEIGHT minus LOW_TOP_DEPTH adds each of its tops outside every crown already found, when the unsmoothed CHM there reaches MIN_HEIGHT: small crowns whose smoothed peak the smoothing pushed below the minimum height. Palms 0.5 m.&lt;/dd&gt;&lt;dt&gt;Gap tops (GAP_DISTANCE; advanced, default 0 = off)&lt;/dt&gt;&lt;dd&gt;Every connected area of canopy farther than GAP_DISTANCE times &lt;i&gt;s&lt;/i&gt; from every tree found (and at least 0.02 &lt;i&gt;s&lt;/i&gt;²) gets a tree at its highest cell when that is a top of its own (see &lt;i&gt;Palm inventory&lt;/i&gt;, whose default, 0.7, this is). It was chosen on plantations; forests were not tuned for it.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Tree tops&lt;/b&gt; (points at the tree positions) with &lt;i&gt;tree_id&lt;/i&gt;, &lt;i&gt;height&lt;/i&gt; (the highest cell of the unsmoothed CHM within the crown, m), &lt;i&gt;crown_area&lt;/i&gt; (m², of the crown polygon), &lt;i&gt;crown_diameter&lt;/i&gt; (m, of the circle of the same area) and &lt;i&gt;rays_corrected&lt;/i&gt;; optionally the &lt;b&gt;crowns&lt;/b&gt; (polygons with the same tree_id) and the &lt;b&gt;crown segments&lt;/b&gt; (raster of crown ids, the pouring segment within the corrected crown); the number of trees (TREE_COUNT) and the Gaussian smoothing window used (SMOOTHING_USED, m; the automatic one when SMOOTHING_SIZE is 0). No top above the minimum height gives empty outputs and a warning.&lt;/p&gt;&lt;h3&gt;Accuracy&lt;/h3&gt;&lt;p&gt;With the defaults, mapping accuracy (matched within 2 m / (trees + detections - matched)): NEON TEAK (9 plots, 295 crown boxes) 0.275, lidR's MixedConifer (205 trees) 0.683, UAS PNW clips (108 analyst tops) recall 0.935; the best lidR-style local-maximum filter tried reached 0.302, 0.691 and 0.880. On 30 generated forest stands of six kinds (docs/accuracy.md) the worst and the median stand reach 0.55 and 0.91 (lidR's lmf(ws = 3): 0.52 and 0.72).&lt;/p&gt;&lt;h3&gt;Caveats&lt;/h3&gt;&lt;p&gt;Suppressed trees under taller crowns cannot be seen from above. Too little smoothing splits crowns with several maxima (palm fronds, broadleaf crowns); too much merges small trees next to tall ones.&lt;/p&gt;&lt;p&gt;References: Weinacker, H., Koch, B. &amp; Weinacker, R. (2004), TreesVis: a software system for simultaneous 3D-real-time visualisation of DTM, DSM, laser raw data, multispectral data, simple tree and building models, ISPRS Archives XXXVI-8/W2; Koch, B., Heyder, U. &amp; Weinacker, H. (2006), Detection of individual tree crowns in airborne lidar data, PE&amp;amp;RS 72(4), 357-363; Kattenborn, T. et al. (2014), ISPRS Archives XL-3, 139-144; Lindeberg, T. (1998), Feature detection with automatic scale selection, IJCV 30(2), 79-116.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Findet einzelne Bäume auf einem Kronenhöhenmodell (nDOM) mit dem &lt;b&gt;Pouring&lt;/b&gt;-Algorithmus von TreesVis und grenzt ihre Kronen mit einer &lt;b&gt;strahlenbasierten Randkorrektur&lt;/b&gt; ab, wie von Kattenborn et al. (2014) für Palmen verwendet:&lt;/p&gt;&lt;ol&gt;&lt;li&gt;das Kronenhöhenmodell wird mit einem Gauß-Filter geglättet (mit einem festen Fenster oder einem, das an den aus dem Kronenhöhenmodell selbst geschätzten &lt;b&gt;Kronenabstand&lt;/b&gt; angepasst ist);&lt;/li&gt;&lt;li&gt;jedes lokale Maximum auf oder über der Mindesthöhe ist eine Baumspitze (ein Plateau ist eine Spitze); Maxima, die innerhalb des Spitzenfensters nicht die höchsten sind oder sich um weniger als die minimale Prominenz über den Sattel zu einem höheren Nachbarn erheben, schließen sich diesem Nachbarn an (optional auch, wenn ihre Vereinigung eine einzige runde Krone bildet), aber nie, wenn beide einen &lt;b&gt;Blob-Marker&lt;/b&gt; enthalten;&lt;/li&gt;&lt;li&gt;jede Zelle gehört zu der Spitze, die ihr Pfad des steilsten Anstiegs erreicht, genau so, als würde man Wasser von den Spitzen bergab bis zu den umgebenden Minima gießen: Segmente enden an Minima, an Sätteln und unterhalb der Mindesthöhe;&lt;/li&gt;&lt;li&gt;Strahlen von jeder Spitze zu ihrem Segmentrand werden korrigiert, wo ihre Länge oder der Winkel zwischen aufeinanderfolgenden Randpunkten unplausibel ist, und abgeschnitten, wo sie über einen Sattel in die nächste Krone übergreifen; der korrigierte Rand ist das Kronenpolygon.&lt;/li&gt;&lt;/ol&gt;&lt;p&gt;Die Standardwerte sind allgemein gehalten (Nadel- und Laubbäume): feste Fenster und Blob-Marker, die dem aus dem Kronenhöhenmodell geschätzten Kronenabstand folgen. Für Palmenplantagen verwenden Sie &lt;i&gt;Palmeninventur aus einer UAV-Punktwolke&lt;/i&gt; oder setzen Sie die unten angegebenen Palmenwerte (wie es das grafische Modell &lt;i&gt;Palmeninventur (Modell)&lt;/i&gt; tut).&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Kronenhöhenmodell&lt;/dt&gt;&lt;dd&gt;Ein Raster der Höhen über Grund in Metern (zum Beispiel aus &lt;i&gt;Kronenhöhenmodell&lt;/i&gt;) in einem projizierten KBS. NoData-Zellen werden ignoriert.&lt;/dd&gt;&lt;dt&gt;Kanal (erweitert, Standard 1)&lt;/dt&gt;&lt;dd&gt;Der Kanal mit den Höhen.&lt;/dd&gt;&lt;dt&gt;Gauß-Glättungsfenster (m, Standard 2.75; 0 = automatisch)&lt;/dt&gt;&lt;dd&gt;Das Kronenhöhenmodell wird mit einem Gauß-Filter geglättet, dessen Fenster von so vielen Metern ±3 Sigma umfasst: &lt;b&gt;Sigma = Fenster / 6&lt;/b&gt; (2.75 m: Sigma 0.46 m, 11 px bei 0.25 m), dieselbe Glättung bei jeder Auflösung. Die Glättung entfernt die kleinen Maxima von Ästen und Wedeln; zu starke Glättung verschmilzt benachbarte Bäume. 2.75 m eignen sich für Nadel- und Laubbäume mit Kronen von 2-8 m auf Kronenhöhenmodellen mit Zellen von 0.25-1 m (auf den realen Flächen bei 1-m-Zellen Kartiergenauigkeit 0.26 / 0.69 auf NEON / MixedConifer, wo ein Fenster von 11 Pixeln, wie dieser Parameter bis 0.1.0 war, 0.11 / 0.24 ergab). &lt;b&gt;0 = automatisch&lt;/b&gt;: Sigma = SMOOTHING_SCALE mal der aus dem Kronenhöhenmodell geschätzte Kronenabstand; ein Fenster von höchstens einer Zelle = keine Glättung. Das verwendete Fenster wird ausgegeben (SMOOTHING_USED, m).&lt;/dd&gt;&lt;dt&gt;Minimale Baumhöhe (m, Standard 3.5)&lt;/dt&gt;&lt;dd&gt;Niedrigere Maxima sind keine Bäume, und Kronen enden auf dieser Höhe.&lt;/dd&gt;&lt;dt&gt;Maximaler Kronenradius (m, Standard 7; 0 = automatisch)&lt;/dt&gt;&lt;dd&gt;Längster Strahl; begrenzt eine Krone. 0: der Kronenabstand, mindestens 3 m.&lt;/dd&gt;&lt;dt&gt;Anzahl der Strahlen (Standard 32)&lt;/dt&gt;&lt;dd&gt;Eckpunkte jedes Kronenpolygons (ein Strahl alle 11.25°).&lt;/dd&gt;&lt;dt&gt;Radius des Spitzenfensters (m, Standard 1.75, erweitert)&lt;/dt&gt;&lt;dd&gt;Eine Baumspitze muss die höchste geglättete Zelle innerhalb dieses Radius sein (wie bei einem Filter für lokale Maxima); ein niedrigeres Maximum wird seinem Nachbarn zugeschlagen. 0 = aus. Wird nicht verwendet, wenn TOP_WINDOW gesetzt ist.&lt;/dd&gt;&lt;dt&gt;Minimale Prominenz einer Baumspitze (m, Standard 0.5, erweitert)&lt;/dt&gt;&lt;dd&gt;Eine Baumspitze muss sich um so viel über den Sattel zu jeder höheren benachbarten Krone erheben; niedrigere Erhebungen (und flache Plateaus gleicher Höhe) schließen sich der höheren Krone an, sodass eine flache Spitze ein Baum ist.&lt;/dd&gt;&lt;dt&gt;Zusammenführungsabstand / -prominenz (MERGE_DISTANCE, MERGE_PROMINENCE; m, Standard 0 = aus / 2, erweitert)&lt;/dt&gt;&lt;dd&gt;Baumspitzen, die näher als dieser Abstand an einer höheren Spitze liegen, bilden eine Krone, außer der Sattel zwischen ihnen ist tiefer als die Prominenz.&lt;/dd&gt;&lt;dt&gt;Spitzentiefe (TOP_DEPTH; m, Standard 0.5, erweitert)&lt;/dt&gt;&lt;dd&gt;Die Baumposition ist der Schwerpunkt der Kronenzellen innerhalb dieser Höhe unter der geglätteten Spitze, die mit der höchsten zusammenhängen (die Mitte des Wedelkranzes einer Palme statt eines einzelnen Wedels; zwei Spitzen in einer Krone setzen den Baum nicht zwischen sie); 0 = die höchste Zelle.&lt;/dd&gt;&lt;dt&gt;Strahlenbasierte Kronenkorrektur (Standard an) und ihre Schwellenwerte (SADDLE_RISE, RADIUS_TOLERANCE, MIN_BORDER_ANGLE; erweitert)&lt;/dt&gt;&lt;dd&gt;Von jeder Baumspitze laufen &lt;i&gt;N&lt;/i&gt; Strahlen nach außen, bis sie das Segment des Baums verlassen, den maximalen Radius erreichen oder einen Sattel überqueren (die geglättete Höhe steigt wieder um mehr als &lt;b&gt;0.5 m&lt;/b&gt; an: Ein Übergreifen in die nächste Krone wird dort abgeschnitten). Ein Randpunkt wird dann auf den Medianradius seiner vier Nachbarstrahlen zurückgesetzt, wenn er um mehr als &lt;b&gt;35 %&lt;/b&gt; (0.35) des Medianradius des Baums sowohl von seinen Nachbarn als auch von diesem Median abweicht oder wenn der Winkel an ihm zwischen seinen benachbarten Randpunkten spitzer als &lt;b&gt;60°&lt;/b&gt; ist. Die korrigierten Randpunkte bilden das Kronenpolygon.&lt;/dd&gt;&lt;dt&gt;Kronenmaßstab (SMOOTHING_SCALE, DEFAULT_SPACING; erweitert, Standard 0.08 und 6 m)&lt;/dt&gt;&lt;dd&gt;Wird von den Blob-Markern (standardmäßig an) verwendet und von allem, was automatisch ist (ein Glättungsfenster von 0, TOP_WINDOW, SHAPE_MERGE, FRAGMENT_AREA, GAP_DISTANCE oder ein maximaler Kronenradius von 0). Der Kronenabstand &lt;i&gt;s&lt;/i&gt; wird aus dem Kronenhöhenmodell geschätzt: der Abstand sqrt(Kronendachfläche / Anzahl der Maxima) der Maxima des mit einem Sigma von 0.18 &lt;i&gt;s&lt;/i&gt; geglätteten Kronenhöhenmodells (ein Fixpunkt), mindestens 0.9 mal der mittlere Abstand benachbarter Maxima (oder die Quadratwurzel der Fläche je Baum eines Pflanzrasters, wo das Kronendach eines zeigt, auch eines Rasters weit über dem ersten Abstand, das die Kronen-Blobs bestätigen, wie bei jungen Palmen; siehe &lt;i&gt;Palmeninventur&lt;/i&gt;), sowie die Art, wie er mit der Baumhöhe wächst, &lt;i&gt;s(h)&lt;/i&gt;. Das automatische Glättungs-Sigma ist SMOOTHING_SCALE mal &lt;i&gt;s&lt;/i&gt; (standardmäßig 0.08; die Palmeninventur verwendet 0.12). Ein Kronenhöhenmodell mit weniger als 12 Maxima sagt nichts über den Abstand aus: Dann wird DEFAULT_SPACING (m) angenommen.&lt;/dd&gt;&lt;dt&gt;Glättungsauswahl (SMOOTHING_CHOICES; erweitert, Standard leer)&lt;/dt&gt;&lt;dd&gt;Bei automatischer Glättung (ein Fenster von 0): weitere Sigmas (Anteile des Kronenabstands, eine Kommaliste wie 0.09, 0.1, 0.11), bei denen die Bäume ebenfalls gesucht werden; einer ersetzt SMOOTHING_SCALE, wenn seine Bäume das Kronendach mit mindestens 20 % weniger Lücken und geteilten Kronen abdecken (siehe &lt;i&gt;Palmeninventur&lt;/i&gt;, deren Standard dies ist). Leer: keine Auswahl. Sie wurde an Plantagen gewählt; für Wälder wurde sie nicht abgestimmt.&lt;/dd&gt;&lt;dt&gt;Spitzenfenster als Anteil des Kronenabstands (TOP_WINDOW; erweitert, Standard 0 = Radius verwenden)&lt;/dt&gt;&lt;dd&gt;Eine Baumspitze muss die höchste geglättete Zelle innerhalb von TOP_WINDOW mal &lt;i&gt;s(h)&lt;/i&gt; auf ihrer Höhe sein (wie lmf(ws = f(h)) von lidR); Palmen 0.25.&lt;/dd&gt;&lt;dt&gt;Formbasierte Zusammenführung (SHAPE_MERGE, MAX_ELONGATION, SHAPE_MERGE_PROMINENCE; erweitert, Standard 0 = aus, 1.5 und 2 m)&lt;/dt&gt;&lt;dd&gt;Eine Baumspitze, die weniger als SHAPE_MERGE_PROMINENCE (m) über dem Sattel zu einem höheren Nachbarn liegt, schließt sich diesem an, wenn ihre Vereinigung noch wie eine einzige Krone aussieht: höchstens SHAPE_MERGE mal &lt;i&gt;s(h)&lt;/i&gt;² Fläche und höchstens MAX_ELONGATION gestreckt (die Quadratwurzel des Verhältnisses ihrer zweiten Momente). Die Wedelbögen einer Palme sind Sektoren einer runden Krone; zwei Nachbarn sind ein gestrecktes Paar. Palmen 1.4; da die Regel kleine Nadelbäume mit ihren Nachbarn verschmilzt, ist sie standardmäßig aus.&lt;/dd&gt;&lt;dt&gt;Fragmente (FRAGMENT_AREA, FRAGMENT_DISTANCE; erweitert, Standard 0 = aus und 0.5)&lt;/dt&gt;&lt;dd&gt;Eine Krone, die kleiner als FRAGMENT_AREA mal &lt;i&gt;s&lt;/i&gt;² ist und deren Spitze innerhalb von FRAGMENT_DISTANCE mal &lt;i&gt;s&lt;/i&gt; von der Spitze einer höheren, größeren Krone liegt, schließt sich dieser an (die Wedel einer niedrigen Palme, die rund um eine Mitte unterhalb der Mindesthöhe über diese hinausragen). Palmen 0.35 und 0.6.&lt;/dd&gt;&lt;dt&gt;Blob-Marker (MARKER_SCALE; erweitert, Standard 0.18; 0 = aus)&lt;/dt&gt;&lt;dd&gt;Die Maxima des skalennormierten Laplacian of Gaussian des Kronenhöhenmodells bei Sigma = MARKER_SCALE mal &lt;i&gt;s&lt;/i&gt; markieren Kronen: Bei etwa dem Kronenradius geteilt durch die Quadratwurzel aus 2 umfasst ein solcher Blob eine ganze Krone, einschließlich Wedelbögen um eine zentrale Mulde oder eines schmalen Speers an der Spitze. Zwei Gruppen, die jeweils einen Marker enthalten, werden nie zusammengeführt (weder per Spitzenfenster noch per Prominenz oder Form; nur MIN_TOP_DISTANCE hebt das auf), und wo Kronen ineinandergreifen (die geglätteten Maxima verschwinden dann schneller als die Kronen), wird der Abstand aus der Anzahl der Blobs abgeleitet, wenn er damit um 13-30 % kleiner ausfällt. Palmen 0.28. Zusammen mit den Markern ohne Spitze (unten) finden sie hohe, schmale Nadelbäume, die das Spitzenfenster mit einem Nachbarn verschmilzt: Auf den UAS-Ausschnitten von docs/accuracy.md stieg die Trefferquote von 0.80 auf 0.94 (lidRs lmf(ws = 3): 0.88), bei MixedConifer von 0.675 auf 0.683 und im mittleren der generierten Waldbestände von 0.64 auf 0.91; NEON fiel von 0.278 auf 0.272 (mehr Erkennungen von Bäumen, die seine Boxen auslassen). 0 = keine Marker (die Ergebnisse der Standardwerte vor ihnen).&lt;/dd&gt;&lt;dt&gt;Nächste Spitzen zweier Bäume (MIN_TOP_DISTANCE; erweitert, Standard 0 = aus)&lt;/dt&gt;&lt;dd&gt;Zwei Spitzen, die näher als MIN_TOP_DISTANCE mal &lt;i&gt;s(h)&lt;/i&gt; auf der Höhe der niedrigeren beieinander liegen, sind ein Baum, auch wenn jede einen Blob-Marker enthält. Palmen 0.35.&lt;/dd&gt;&lt;dt&gt;Marker ohne Spitze (ORPHAN_DISTANCE, ORPHAN_DROP; erweitert, Standard 0.6 und 1 m; 0 = aus)&lt;/dt&gt;&lt;dd&gt;Mit Blob-Markern: Ein Marker, der weiter als ORPHAN_DISTANCE mal &lt;i&gt;s&lt;/i&gt; von jeder Spitze entfernt liegt und wo das geglättete Kronenhöhenmodell mehr als ORPHAN_DROP (m) unter der Spitze des Segments liegt, das ihn enthält, wird zu einem eigenen Baum (eine niedrigere Krone an der Flanke eines höheren Nachbarn), gesetzt an den Marker. Ebenso für Palmen.&lt;/dd&gt;&lt;dt&gt;Niedrige Kronen (LOW_TOP_DEPTH; erweitert, Standard 0 = aus)&lt;/dt&gt;&lt;dd&gt;Ein zweiter Pouring-Durchgang ab MIN_HEIGHT minus LOW_TOP_DEPTH fügt jede seiner Spitzen außerhalb aller bereits gefundenen Kronen hinzu, wenn das ungeglättete CHM dort MIN_HEIGHT erreicht: kleine Kronen, deren geglätteten Gipfel die Glättung unter die Mindesthöhe gedrückt hat. Palmen 0.5 m.&lt;/dd&gt;&lt;dt&gt;Lückenspitzen (GAP_DISTANCE; erweitert, Standard 0 = aus)&lt;/dt&gt;&lt;dd&gt;Jede zusammenhängende Fläche Kronendach weiter als GAP_DISTANCE mal &lt;i&gt;s&lt;/i&gt; von jedem gefundenen Baum (und mindestens 0.02 &lt;i&gt;s&lt;/i&gt;²) erhält einen Baum an ihrer höchsten Zelle, wenn diese eine eigene Spitze ist (siehe &lt;i&gt;Palmeninventur&lt;/i&gt;, deren Standard, 0.7, dies ist). Es wurde auf Plantagen gewählt; für Wälder wurde es nicht abgestimmt.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;p&gt;&lt;b&gt;Baumspitzen&lt;/b&gt; (Punkte an den Baumpositionen) mit &lt;i&gt;tree_id&lt;/i&gt;, &lt;i&gt;height&lt;/i&gt; (die höchste Zelle des ungeglätteten Kronenhöhenmodells innerhalb der Krone, m), &lt;i&gt;crown_area&lt;/i&gt; (m², des Kronenpolygons), &lt;i&gt;crown_diameter&lt;/i&gt; (m, des flächengleichen Kreises) und &lt;i&gt;rays_corrected&lt;/i&gt;; optional die &lt;b&gt;Kronen&lt;/b&gt; (Polygone mit derselben tree_id) und die &lt;b&gt;Kronensegmente&lt;/b&gt; (Raster der Kronen-IDs, das Pouring-Segment innerhalb der korrigierten Krone); die Anzahl der Bäume (TREE_COUNT) und das verwendete Gauß-Glättungsfenster (SMOOTHING_USED, m; das automatisch bestimmte, wenn SMOOTHING_SIZE 0 ist). Liegt keine Spitze über der Mindesthöhe, sind die Ausgaben leer, und es wird eine Warnung ausgegeben.&lt;/p&gt;&lt;h3&gt;Genauigkeit&lt;/h3&gt;&lt;p&gt;Mit den Standardwerten beträgt die Kartierungsgenauigkeit (innerhalb von 2 m zugeordnet / (Bäume + Erkennungen - zugeordnete)): NEON TEAK (9 Flächen, 295 Kronenboxen) 0.275, MixedConifer von lidR (205 Bäume) 0.683, UAS-PNW-Ausschnitte (108 von Analysten bestimmte Spitzen) Trefferquote 0.935; der beste getestete lokale Maximumfilter im Stil von lidR erreichte 0.302, 0.691 und 0.880. Auf 30 generierten Waldbeständen sechs verschiedener Arten (docs/accuracy.md) erreichen der schlechteste und der mittlere Bestand 0.55 und 0.91 (lidRs lmf(ws = 3): 0.52 und 0.72).&lt;/p&gt;&lt;h3&gt;Einschränkungen&lt;/h3&gt;&lt;p&gt;Unterständige Bäume unter höheren Kronen sind von oben nicht zu sehen. Zu wenig Glättung teilt Kronen mit mehreren Maxima (Palmwedel, Laubbaumkronen); zu viel verschmilzt kleine Bäume mit benachbarten hohen.&lt;/p&gt;&lt;p&gt;Literatur: Weinacker, H., Koch, B. &amp; Weinacker, R. (2004), TreesVis: a software system for simultaneous 3D-real-time visualisation of DTM, DSM, laser raw data, multispectral data, simple tree and building models, ISPRS Archives XXXVI-8/W2; Koch, B., Heyder, U. &amp; Weinacker, H. (2006), Detection of individual tree crowns in airborne lidar data, PE&amp;amp;RS 72(4), 357-363; Kattenborn, T. et al. (2014), ISPRS Archives XL-3, 139-144; Lindeberg, T. (1998), Feature detection with automatic scale selection, IJCV 30(2), 79-116.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>SampleSceneAlgorithm</name>
    <message>
        <location filename="../algorithms/sample_scene.py" line="49"/>
        <source>Kind of scene</source>
        <translation>Art der Szene</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="49"/>
        <source>Orchard (rows of bushes)</source>
        <translation>Obstanlage (Buschreihen)</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="49"/>
        <source>Plantation (palms)</source>
        <translation>Plantage (Palmen)</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="53"/>
        <source>Size (m, a square)</source>
        <translation>Größe (m, ein Quadrat)</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="56"/>
        <source>Density (points/m²)</source>
        <translation>Dichte (Punkte/m²)</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="59"/>
        <source>Random seed</source>
        <translation>Zufallsstartwert</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="60"/>
        <source>Classify the points with their true classes</source>
        <translation>Punkte mit ihren wahren Klassen klassifizieren</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="63"/>
        <source>Unlabelled edge around every bush (m)</source>
        <translation>Unmarkierter Rand um jeden Busch (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="65"/>
        <source>Sample point cloud</source>
        <translation>Beispiel-Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="135"/>
        <source>Reference trees</source>
        <translation>Referenzbäume</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="69"/>
        <source>Labelled obstacle and driveable areas (orchard)</source>
        <translation>Markierte Hindernis- und befahrbare Flächen (Obstanlage)</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="72"/>
        <source>Points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="73"/>
        <source>Trees or bushes</source>
        <translation>Bäume oder Büsche</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="86"/>
        <source>The size and the density must be positive numbers, e.g. 40 m and 300 points/m².</source>
        <translation>Größe und Dichte müssen positive Zahlen sein, z. B. 40 m und 300 Punkte/m².</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="90"/>
        <source>A scene of {0:g} x {0:g} m at {1:g} points/m² would have about {2:,.0f} points, more than the {3:,} a sample may have. Choose a smaller size or density.</source>
        <translation>Eine Szene von {0:g} x {0:g} m mit {1:g} Punkten/m² hätte etwa {2:,.0f} Punkte, mehr als die {3:,}, die ein Beispiel haben darf. Wählen Sie eine kleinere Größe oder Dichte.</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="97"/>
        <source>Labelled obstacle and driveable areas are made for orchards only; the plantation has reference trees instead (Reference trees).</source>
        <translation>Markierte Hindernis- und befahrbare Flächen gibt es nur für Obstanlagen; die Plantage hat stattdessen Referenzbäume (Referenzbäume).</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="102"/>
        <source>Generating an orchard of {0:g} x {0:g} m, about {1:,.0f} points</source>
        <translation>Erzeuge eine Obstanlage von {0:g} x {0:g} m, etwa {1:,.0f} Punkte</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="102"/>
        <source>Generating a plantation of {0:g} x {0:g} m, about {1:,.0f} points</source>
        <translation>Erzeuge eine Plantage von {0:g} x {0:g} m, etwa {1:,.0f} Punkte</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="117"/>
        <source>Writing {0}</source>
        <translation>Schreibe {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="149"/>
        <source>Labelled areas</source>
        <translation>Markierte Flächen</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="150"/>
        <source>{0:,} points and {1} bushes written; CRS {2}.</source>
        <translation>{0:,} Punkte und {1} Büsche geschrieben; KBS {2}.</translation>
    </message>
    <message>
        <location filename="../algorithms/sample_scene.py" line="150"/>
        <source>{0:,} points and {1} trees written; CRS {2}.</source>
        <translation>{0:,} Punkte und {1} Bäume geschrieben; KBS {2}.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="227"/>
        <source>Generate sample scene</source>
        <translation>Beispielszene erzeugen</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="228"/>
        <source>&lt;p&gt;Generates a synthetic UAV point cloud of an orchard (rows of bushes) or a palm plantation, with its truth, so that Grove's workflows can be tried inside QGIS without data of your own. The cloud imitates a photogrammetric one: uneven density, holes, noise, a few outliers, colours, and the sides of the plants seen obliquely. It is in EPSG:32632 (UTM 32N, metres).&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Kind of scene (default Orchard)&lt;/dt&gt;&lt;dd&gt;Orchard: hedgerow rows of bushes 1-1.5 m high on grass, for the orchard map and its evaluation. Plantation: oil palms (4-18 m) with some broadleaf trees and shrubs, for the palm inventory and its accuracy.&lt;/dd&gt;&lt;dt&gt;Size (m, a square; default 40)&lt;/dt&gt;&lt;dd&gt;Edge of the square scene, 5-2000 m.&lt;/dd&gt;&lt;dt&gt;Density (points/m², default 300)&lt;/dt&gt;&lt;dd&gt;Mean number of points per square metre; UAV photogrammetry gives 100-3000. A scene may have at most 20 million points (size² x density): choose a smaller size or density for more.&lt;/dd&gt;&lt;dt&gt;Random seed (default 1)&lt;/dt&gt;&lt;dd&gt;The same seed gives the same scene.&lt;/dd&gt;&lt;dt&gt;Classify the points with their true classes (advanced, default off)&lt;/dt&gt;&lt;dd&gt;Off: every point is unclassified (0), as straight out of photogrammetry. On: ground 2, grass and low vegetation 3, tall grass and broadleaf trees 4, bushes and palms 5, outliers 7 and 18. The true class is always kept in the extra dimension TruthClass.&lt;/dd&gt;&lt;dt&gt;Unlabelled edge around every bush (m, advanced, default 0.15)&lt;/dt&gt;&lt;dd&gt;The labelled areas leave this much out on both sides of every bush outline, as a careful labeller would.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Sample point cloud&lt;/dt&gt;&lt;dd&gt;LAZ (or LAS) file.&lt;/dd&gt;&lt;dt&gt;Reference trees (optional)&lt;/dt&gt;&lt;dd&gt;One point per palm or broadleaf tree (plantation) or per bush (orchard) with tree_id, height (m), crown_diameter (m; the bush's width for an orchard) and species: the reference of grove:detectionaccuracy.&lt;/dd&gt;&lt;dt&gt;Labelled obstacle and driveable areas (orchard, optional)&lt;/dt&gt;&lt;dd&gt;Polygons with the text field class: obstacle (the true bush footprints, shrunk by the edge) and free (the rest of the field, less the footprints grown by the edge): the labels of grove:thresholdevaluation (Label field class, Obstacle values obstacle). Plantations have none.&lt;/dd&gt;&lt;/dl&gt;&lt;p&gt;&lt;b&gt;POINT_COUNT&lt;/b&gt; and &lt;b&gt;TREE_COUNT&lt;/b&gt; give the numbers of points and of trees or bushes.&lt;/p&gt;&lt;p&gt;References: the orchards imitate the scenes of Deriving precise orchard maps for unmanned ground vehicles from UAV images (the orchard-map recipe); the plantations those of Kattenborn, T., Sperlich, M., Bataua, K. &amp;amp; Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Erzeugt eine synthetische UAV-Punktwolke einer Obstanlage (Buschreihen) oder einer Palmenplantage samt Referenzdaten (der Wahrheit), damit Sie die Arbeitsabläufe von Grove in QGIS ohne eigene Daten ausprobieren können. Die Punktwolke ahmt eine photogrammetrische nach: ungleichmäßige Dichte, Löcher, Rauschen, einige Ausreißer, Farben und schräg gesehene Seiten der Pflanzen. Sie liegt in EPSG:32632 (UTM 32N, Meter).&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Art der Szene (Standard Obstanlage)&lt;/dt&gt;&lt;dd&gt;Obstanlage: heckenartige Buschreihen von 1-1.5 m Höhe auf Gras, für die Obstanlagenkarte und ihre Bewertung. Plantage: Ölpalmen (4-18 m) mit einigen Laubbäumen und Sträuchern, für die Palmeninventur und ihre Genauigkeit.&lt;/dd&gt;&lt;dt&gt;Größe (m, ein Quadrat; Standard 40)&lt;/dt&gt;&lt;dd&gt;Kantenlänge der quadratischen Szene, 5-2000 m.&lt;/dd&gt;&lt;dt&gt;Dichte (Punkte/m², Standard 300)&lt;/dt&gt;&lt;dd&gt;Mittlere Anzahl der Punkte je Quadratmeter; UAV-Photogrammetrie liefert 100-3000. Eine Szene darf höchstens 20 Millionen Punkte haben (Größe² x Dichte): Würden es mehr, wählen Sie eine kleinere Größe oder Dichte.&lt;/dd&gt;&lt;dt&gt;Zufallsstartwert (Standard 1)&lt;/dt&gt;&lt;dd&gt;Derselbe Startwert ergibt dieselbe Szene.&lt;/dd&gt;&lt;dt&gt;Punkte mit ihren wahren Klassen klassifizieren (erweitert, Standard aus)&lt;/dt&gt;&lt;dd&gt;Aus: Jeder Punkt ist unklassifiziert (0), wie direkt aus der Photogrammetrie. An: Boden 2, Gras und niedrige Vegetation 3, hohes Gras und Laubbäume 4, Büsche und Palmen 5, Ausreißer 7 und 18. Die wahre Klasse bleibt immer in der Zusatzdimension TruthClass erhalten.&lt;/dd&gt;&lt;dt&gt;Unmarkierter Rand um jeden Busch (m, erweitert, Standard 0.15)&lt;/dt&gt;&lt;dd&gt;Die markierten Flächen lassen auf beiden Seiten jedes Buschumrisses so viel aus, wie es ein sorgfältiger Bearbeiter beim Markieren tun würde.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Beispiel-Punktwolke&lt;/dt&gt;&lt;dd&gt;LAZ- (oder LAS-)Datei.&lt;/dd&gt;&lt;dt&gt;Referenzbäume (optional)&lt;/dt&gt;&lt;dd&gt;Ein Punkt je Palme oder Laubbaum (Plantage) bzw. je Busch (Obstanlage) mit tree_id, height (m), crown_diameter (m; bei einer Obstanlage die Breite des Buschs) und species: die Referenz für grove:detectionaccuracy.&lt;/dd&gt;&lt;dt&gt;Markierte Hindernis- und befahrbare Flächen (Obstanlage, optional)&lt;/dt&gt;&lt;dd&gt;Polygone mit dem Textfeld class: obstacle (die wahren Grundflächen der Büsche, um den Rand verkleinert) und free (der Rest des Feldes, abzüglich der um den Rand vergrößerten Grundflächen): die Labels für grove:thresholdevaluation (Label-Feld class, Hinderniswerte obstacle). Plantagen haben keine.&lt;/dd&gt;&lt;/dl&gt;&lt;p&gt;&lt;b&gt;POINT_COUNT&lt;/b&gt; und &lt;b&gt;TREE_COUNT&lt;/b&gt; geben die Anzahl der Punkte und der Bäume bzw. Büsche an.&lt;/p&gt;&lt;p&gt;Literatur: Die Obstanlagen ahmen die Szenen aus Deriving precise orchard maps for unmanned ground vehicles from UAV images nach (das Rezept der Obstanlagenkarte), die Plantagen die aus Kattenborn, T., Sperlich, M., Bataua, K. &amp;amp; Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>ThresholdEvaluationAlgorithm</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="231"/>
        <source>Evaluate map against labelled areas</source>
        <translation>Karte anhand gelabelter Flächen bewerten</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="62"/>
        <source>Input raster</source>
        <translation>Eingaberaster</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="63"/>
        <source>Band</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="66"/>
        <source>Labelled areas (polygons)</source>
        <translation>Gelabelte Flächen (Polygone)</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="68"/>
        <source>Label field</source>
        <translation>Label-Feld</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="71"/>
        <source>Obstacle values (comma list)</source>
        <translation>Hinderniswerte (kommagetrennte Liste)</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="74"/>
        <source>Threshold (empty: chosen by the criterion)</source>
        <translation>Schwellenwert (leer: nach Kriterium gewählt)</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="77"/>
        <source>Criterion for choosing the threshold</source>
        <translation>Kriterium für die Wahl des Schwellenwerts</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="77"/>
        <source>Maximum F1</source>
        <translation>Maximales F1</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="77"/>
        <source>Youden&apos;s J (recall - false-positive rate)</source>
        <translation>Youden-J (Trefferquote - Falsch-positiv-Rate)</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="77"/>
        <source>Precision = recall (break-even)</source>
        <translation>Genauigkeit = Trefferquote (Break-even)</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="81"/>
        <source>Report</source>
        <translation>Bericht</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="81"/>
        <source>HTML files (*.html)</source>
        <translation>HTML-Dateien (*.html)</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="83"/>
        <source>Sweep table</source>
        <translation>Schwellenwert-Tabelle</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="83"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="86"/>
        <source>Obstacle map (thresholded)</source>
        <translation>Hinderniskarte (mit Schwellenwert)</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="89"/>
        <source>Threshold</source>
        <translation>Schwellenwert</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="89"/>
        <source>Precision</source>
        <translation>Genauigkeit (Precision)</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="89"/>
        <source>Recall</source>
        <translation>Trefferquote (Recall)</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="89"/>
        <source>F1</source>
        <translation>F1</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="89"/>
        <source>Accuracy</source>
        <translation>Gesamtgenauigkeit</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="89"/>
        <source>ROC AUC</source>
        <translation>ROC AUC</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="89"/>
        <source>Obstacle cells evaluated</source>
        <translation>Bewertete Hinderniszellen</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="89"/>
        <source>Driveable cells evaluated</source>
        <translation>Bewertete befahrbare Zellen</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="89"/>
        <source>Labelled cells excluded</source>
        <translation>Ausgeschlossene gelabelte Zellen</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="106"/>
        <source>The input raster could not be loaded. Choose a raster layer or file.</source>
        <translation>Das Eingaberaster konnte nicht geladen werden. Wählen Sie einen Rasterlayer oder eine Rasterdatei.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="110"/>
        <source>The input raster &apos;{0}&apos; comes from the &apos;{1}&apos; provider; Grove reads raster files through GDAL. Save it as a GeoTIFF first (Raster &gt; Conversion &gt; Translate).</source>
        <translation>Das Eingaberaster '{0}' stammt vom Datenanbieter '{1}'; Grove liest Rasterdateien über GDAL. Speichern Sie es zuerst als GeoTIFF (Raster &gt; Konvertierung &gt; Übersetzen).</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="133"/>
        <source>labels</source>
        <translation>Labels</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="135"/>
        <source>The label layer &apos;{0}&apos; has {1} geometries, not polygons. Draw the labelled areas as polygons (a polygon layer), or convert closed lines with &apos;Lines to polygons&apos;.</source>
        <translation>Der Label-Layer '{0}' hat {1}-Geometrien, keine Polygone. Zeichnen Sie die gelabelten Flächen als Polygone (ein Polygonlayer) oder wandeln Sie geschlossene Linien mit 'Linien zu Polygonen' um.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="142"/>
        <source>The label layer &apos;{0}&apos; has no field &apos;{1}&apos;. Choose one of its fields: {2}.</source>
        <translation>Der Label-Layer '{0}' hat kein Feld '{1}'. Wählen Sie eines seiner Felder: {2}.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="142"/>
        <source>(none)</source>
        <translation>(keine)</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="152"/>
        <source>Only one of the raster and the label layer has a CRS; the labels are used as if they were in the raster&apos;s CRS.</source>
        <translation>Nur das Raster oder nur der Label-Layer hat ein KBS; die Labels werden verwendet, als lägen sie im KBS des Rasters.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="177"/>
        <source>Feature {0} of &apos;{1}&apos; could not be reprojected to the raster&apos;s CRS ({2}). Check the label layer&apos;s CRS.</source>
        <translation>Objekt {0} von '{1}' konnte nicht in das KBS des Rasters ({2}) reprojiziert werden. Prüfen Sie das KBS des Label-Layers.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="189"/>
        <source>{0} feature(s) of &apos;{1}&apos; have no label (NULL in &apos;{2}&apos;) and were ignored.</source>
        <translation>{0} Objekt(e) von '{1}' haben kein Label (NULL in '{2}') und wurden ignoriert.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="193"/>
        <source>The label layer &apos;{0}&apos; has no labelled polygon with an area ({1} without a label, {2} empty). Draw labelled polygons and fill in &apos;{3}&apos;.</source>
        <translation>Der Label-Layer '{0}' hat kein gelabeltes Polygon mit einer Fläche ({1} ohne Label, {2} leer). Zeichnen Sie gelabelte Polygone und füllen Sie '{3}' aus.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="202"/>
        <source>No label polygon is an obstacle: none of the values of &apos;{0}&apos; ({1}) is one of the obstacle values &apos;{2}&apos;. Set &apos;Obstacle values&apos; to the values that mean obstacle, or label some obstacles.</source>
        <translation>Kein Label-Polygon ist ein Hindernis: Keiner der Werte von '{0}' ({1}) gehört zu den Hinderniswerten '{2}'. Setzen Sie 'Hinderniswerte' auf die Werte, die Hindernis bedeuten, oder labeln Sie einige Hindernisse.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="207"/>
        <source>No label polygon is driveable: every value of &apos;{0}&apos; ({1}) is an obstacle value (&apos;{2}&apos;). Label some driveable areas, or take their value out of &apos;Obstacle values&apos;.</source>
        <translation>Kein Label-Polygon ist befahrbar: Jeder Wert von '{0}' ({1}) ist ein Hinderniswert ('{2}'). Labeln Sie einige befahrbare Flächen oder nehmen Sie deren Wert aus 'Hinderniswerte' heraus.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="223"/>
        <source>The label layer could not be loaded. Choose a polygon layer.</source>
        <translation>Der Label-Layer konnte nicht geladen werden. Wählen Sie einen Polygonlayer.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="227"/>
        <source>&apos;Obstacle values&apos; is empty. Give the label values that mean obstacle, separated by commas, e.g. &apos;obstacle,1&apos;.</source>
        <translation>'Hinderniswerte' ist leer. Geben Sie die Label-Werte, die Hindernis bedeuten, durch Kommas getrennt an, z. B. 'obstacle,1'.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="238"/>
        <source>Choose a file for the report.</source>
        <translation>Wählen Sie eine Datei für den Bericht.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="243"/>
        <source>The output &apos;{0}&apos; is the input raster; Grove never overwrites its input. Choose another file name.</source>
        <translation>Die Ausgabe '{0}' ist das Eingaberaster; Grove überschreibt nie seine Eingabe. Wählen Sie einen anderen Dateinamen.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="248"/>
        <source>The obstacle map &apos;{0}&apos; must be a GeoTIFF: give it a .tif name.</source>
        <translation>Die Hinderniskarte '{0}' muss ein GeoTIFF sein: Geben Sie ihr einen .tif-Namen.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="253"/>
        <source>Reading the labels from {0}</source>
        <translation>Lese die Labels aus {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="260"/>
        <source>Reading {0} x {1} cells of band {2} of {3}</source>
        <translation>Lese {0} x {1} Zellen von Kanal {2} von {3}</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="272"/>
        <source>Threshold {0:.6g} ({1}): precision {2:.4f}, recall {3:.4f}, F1 {4:.4f}, accuracy {5:.4f}, ROC AUC {6:.4f}; {7} obstacle and {8} driveable cells, {9} excluded.</source>
        <translation>Schwellenwert {0:.6g} ({1}): Genauigkeit {2:.4f}, Trefferquote {3:.4f}, F1 {4:.4f}, Gesamtgenauigkeit {5:.4f}, ROC AUC {6:.4f}; {7} Hindernis- und {8} befahrbare Zellen, {9} ausgeschlossen.</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="303"/>
        <source>Writing the obstacle map {0}</source>
        <translation>Schreibe die Hinderniskarte {0}</translation>
    </message>
    <message>
        <location filename="../algorithms/threshold_evaluation.py" line="307"/>
        <source>Obstacle map (≥ {0:.6g})</source>
        <translation>Hinderniskarte (≥ {0:.6g})</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="232"/>
        <source>&lt;p&gt;Judges a single-band raster, such as the occupancy map of &lt;i&gt;UAV orchard map&lt;/i&gt;, a canopy height model or any other raster, against polygons you drew over clearly driveable and clearly obstructed areas (for example on an orthoimage). It picks a threshold, or tests yours, and reports precision, recall, F1, accuracy and the ROC AUC, with pictures that show how well the two classes separate. As in &quot;Deriving precise orchard maps for unmanned ground vehicles from UAV images&quot;: &lt;i&gt;using a threshold of 0.4013 the two classes are almost linearly separable, with precision and recall both over 0.97&lt;/i&gt;.&lt;/p&gt;&lt;h3&gt;Rules&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Cells.&lt;/b&gt; A cell counts for a polygon when its centre lies inside it (holes are holes; as GDAL&apos;s &lt;i&gt;Rasterize&lt;/i&gt; without &apos;all touched&apos;).&lt;/li&gt;&lt;li&gt;&lt;b&gt;Classes.&lt;/b&gt; Obstacle is the positive class. A cell is predicted obstacle when its value &amp;ge; the threshold.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Excluded cells.&lt;/b&gt; Cells covered by polygons of both classes are excluded and counted. So are nodata cells, and cells outside the raster.&lt;/li&gt;&lt;li&gt;&lt;b&gt;CRS.&lt;/b&gt; Labels in another CRS are reprojected on the fly to the raster&apos;s CRS.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Repeat calls.&lt;/b&gt; Metrics are exact counts; the same call twice gives the same numbers.&lt;/li&gt;&lt;/ul&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Input raster&lt;/dt&gt;&lt;dd&gt;Any single-band raster file GDAL reads, north-up. Higher values must mean &apos;more obstacle&apos; (occupancy, height).&lt;/dd&gt;&lt;dt&gt;Band (default 1)&lt;/dt&gt;&lt;dd&gt;The band to evaluate.&lt;/dd&gt;&lt;dt&gt;Labelled areas&lt;/dt&gt;&lt;dd&gt;A polygon layer in any CRS. Label clear areas only and leave the edges of objects out: the method labels about 87 % of the field.&lt;/dd&gt;&lt;dt&gt;Label field&lt;/dt&gt;&lt;dd&gt;The field holding each polygon&apos;s class. Features whose label is NULL are ignored (and counted in the report).&lt;/dd&gt;&lt;dt&gt;Obstacle values (default &quot;obstacle,1&quot;)&lt;/dt&gt;&lt;dd&gt;Comma list of the field values that mean obstacle; every other value is driveable. Case does not matter, and 1, 1.0 and &apos;1&apos; are the same.&lt;/dd&gt;&lt;dt&gt;Threshold (optional)&lt;/dt&gt;&lt;dd&gt;Test this threshold, in raster units. Leave it empty to have one chosen by the criterion. A threshold outside the values of the labelled cells is allowed, with a warning.&lt;/dd&gt;&lt;dt&gt;Criterion (default maximum F1)&lt;/dt&gt;&lt;dd&gt;How the threshold is chosen: &lt;i&gt;maximum F1&lt;/i&gt; (balance of precision and recall); &lt;i&gt;Youden&apos;s J&lt;/i&gt; (maximum recall &amp;minus; false-positive rate: balances the two error rates whatever the class sizes); &lt;i&gt;precision = recall&lt;/i&gt; (the break-even point). Ties go to the lowest threshold, the safer side.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Report&lt;/b&gt; (HTML): one self-contained file, pictures embedded, that opens from an e-mail: the numbers, the confusion matrix, precision&amp;ndash;recall and ROC curves with the threshold marked, histograms of the values per class with the threshold line, the thresholds of all three criteria, and the excluded cells and why.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Sweep table&lt;/b&gt; (optional CSV): threshold, TP, FP, TN, FN, precision, recall, F1, accuracy and Youden&apos;s J for every threshold of the sweep.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Obstacle map&lt;/b&gt; (optional): 1 obstacle, 0 driveable, nodata (255) where the input is nodata, on the input&apos;s grid; styled black / white, nodata amber.&lt;/li&gt;&lt;li&gt;Numbers: THRESHOLD, PRECISION, RECALL, F1, ACCURACY, ROC_AUC, N_OBSTACLE_CELLS, N_FREE_CELLS, N_EXCLUDED_CELLS.&lt;/li&gt;&lt;/ul&gt;&lt;h3&gt;The sweep&lt;/h3&gt;&lt;p&gt;Every distinct value of the labelled cells is tried as a threshold when there are at most 100,000 of them; otherwise a fine grid of 100,000 evenly spaced thresholds (the report says which). It is vectorised: 100 million labelled cells take seconds.&lt;/p&gt;&lt;p&gt;Caveats: precision is undefined when no cell is predicted obstacle. The numbers describe the labelled areas only, which are the clear cases; edges of objects, left out of the labels, are harder.&lt;/p&gt;&lt;p&gt;References: van Rijsbergen (1979), Information Retrieval (F1, break-even); Youden (1950), Cancer 3, 32&amp;ndash;35; Fawcett (2006), An introduction to ROC analysis, Pattern Recognition Letters 27, 861&amp;ndash;874.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Bewertet ein einkanaliges Raster, etwa die Belegungskarte aus &lt;i&gt;UAV-Obstanlagenkarte&lt;/i&gt;, ein Kronenhöhenmodell oder ein beliebiges anderes Raster, anhand von Polygonen, die Sie über eindeutig befahrbaren und eindeutig versperrten Flächen gezeichnet haben (zum Beispiel auf einem Orthobild). Es wählt einen Schwellenwert oder testet Ihren und berichtet Genauigkeit (Precision), Trefferquote (Recall), F1, Gesamtgenauigkeit und die ROC AUC, mit Abbildungen, die zeigen, wie gut sich die beiden Klassen trennen. Wie in „Deriving precise orchard maps for unmanned ground vehicles from UAV images“: &lt;i&gt;Mit einem Schwellenwert von 0.4013 sind die beiden Klassen nahezu linear trennbar, mit Genauigkeit und Trefferquote beide über 0.97&lt;/i&gt;.&lt;/p&gt;&lt;h3&gt;Regeln&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Zellen.&lt;/b&gt; Eine Zelle zählt für ein Polygon, wenn ihr Mittelpunkt darin liegt (Löcher sind Löcher; wie GDALs &lt;i&gt;Rasterize&lt;/i&gt; ohne 'all touched').&lt;/li&gt;&lt;li&gt;&lt;b&gt;Klassen.&lt;/b&gt; Hindernis ist die positive Klasse. Eine Zelle wird als Hindernis vorhergesagt, wenn ihr Wert &amp;ge; dem Schwellenwert ist.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Ausgeschlossene Zellen.&lt;/b&gt; Zellen, die von Polygonen beider Klassen bedeckt sind, werden ausgeschlossen und gezählt. Ebenso NoData-Zellen und Zellen außerhalb des Rasters.&lt;/li&gt;&lt;li&gt;&lt;b&gt;KBS.&lt;/b&gt; Labels in einem anderen KBS werden spontan in das KBS des Rasters reprojiziert.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Wiederholte Aufrufe.&lt;/b&gt; Die Metriken sind exakte Zählungen; derselbe Aufruf ergibt zweimal dieselben Zahlen.&lt;/li&gt;&lt;/ul&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Eingaberaster&lt;/dt&gt;&lt;dd&gt;Jede einkanalige, nordausgerichtete Rasterdatei, die GDAL liest. Höhere Werte müssen 'mehr Hindernis' bedeuten (Belegung, Höhe).&lt;/dd&gt;&lt;dt&gt;Kanal (Standard 1)&lt;/dt&gt;&lt;dd&gt;Der zu bewertende Kanal.&lt;/dd&gt;&lt;dt&gt;Gelabelte Flächen&lt;/dt&gt;&lt;dd&gt;Ein Polygonlayer in einem beliebigen KBS. Labeln Sie nur eindeutige Flächen und lassen Sie die Ränder von Objekten aus: Die Methode labelt etwa 87 % des Feldes.&lt;/dd&gt;&lt;dt&gt;Label-Feld&lt;/dt&gt;&lt;dd&gt;Das Feld mit der Klasse jedes Polygons. Objekte, deren Label NULL ist, werden ignoriert (und im Bericht gezählt).&lt;/dd&gt;&lt;dt&gt;Hinderniswerte (Standard &quot;obstacle,1&quot;)&lt;/dt&gt;&lt;dd&gt;Kommagetrennte Liste der Feldwerte, die Hindernis bedeuten; jeder andere Wert ist befahrbar. Groß-/Kleinschreibung spielt keine Rolle, und 1, 1.0 und '1' sind dasselbe.&lt;/dd&gt;&lt;dt&gt;Schwellenwert (optional)&lt;/dt&gt;&lt;dd&gt;Diesen Schwellenwert testen, in Rastereinheiten. Lassen Sie ihn leer, um einen nach dem Kriterium wählen zu lassen. Ein Schwellenwert außerhalb der Werte der gelabelten Zellen ist erlaubt, mit einer Warnung.&lt;/dd&gt;&lt;dt&gt;Kriterium (Standard maximales F1)&lt;/dt&gt;&lt;dd&gt;Wie der Schwellenwert gewählt wird: &lt;i&gt;maximales F1&lt;/i&gt; (Ausgleich von Genauigkeit und Trefferquote); &lt;i&gt;Youden-J&lt;/i&gt; (maximale Trefferquote &amp;minus; Falsch-positiv-Rate: gleicht die beiden Fehlerraten unabhängig von den Klassengrößen aus); &lt;i&gt;Genauigkeit = Trefferquote&lt;/i&gt; (der Break-even-Punkt). Bei Gleichstand gewinnt der niedrigste Schwellenwert, die sicherere Seite.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;ul&gt;&lt;li&gt;&lt;b&gt;Bericht&lt;/b&gt; (HTML): eine eigenständige Datei mit eingebetteten Abbildungen, die sich auch aus einer E-Mail öffnen lässt: die Kennzahlen, die Konfusionsmatrix, Genauigkeit&amp;ndash;Trefferquote- und ROC-Kurven mit markiertem Schwellenwert, Histogramme der Werte je Klasse mit der Schwellenwertlinie, die Schwellenwerte aller drei Kriterien sowie die ausgeschlossenen Zellen und warum.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Schwellenwert-Tabelle&lt;/b&gt; (optional, CSV): Schwellenwert, TP, FP, TN, FN, Genauigkeit, Trefferquote, F1, Gesamtgenauigkeit und Youden-J für jeden Schwellenwert des Durchlaufs.&lt;/li&gt;&lt;li&gt;&lt;b&gt;Hinderniskarte&lt;/b&gt; (optional): 1 Hindernis, 0 befahrbar, NoData (255), wo die Eingabe NoData ist, im Raster der Eingabe; schwarz / weiß gestaltet, NoData bernsteinfarben.&lt;/li&gt;&lt;li&gt;Kennzahlen: THRESHOLD, PRECISION, RECALL, F1, ACCURACY, ROC_AUC, N_OBSTACLE_CELLS, N_FREE_CELLS, N_EXCLUDED_CELLS.&lt;/li&gt;&lt;/ul&gt;&lt;h3&gt;Der Durchlauf&lt;/h3&gt;&lt;p&gt;Jeder unterschiedliche Wert der gelabelten Zellen wird als Schwellenwert ausprobiert, wenn es höchstens 100,000 davon gibt; andernfalls ein feines Raster von 100,000 gleichmäßig verteilten Schwellenwerten (der Bericht sagt, welches). Der Durchlauf ist vektorisiert: 100 Millionen gelabelte Zellen dauern Sekunden.&lt;/p&gt;&lt;p&gt;Einschränkungen: Die Genauigkeit ist undefiniert, wenn keine Zelle als Hindernis vorhergesagt wird. Die Kennzahlen beschreiben nur die gelabelten Flächen, also die eindeutigen Fälle; die Ränder von Objekten, die in den Labels ausgelassen sind, sind schwieriger.&lt;/p&gt;&lt;p&gt;Literatur: van Rijsbergen (1979), Information Retrieval (F1, Break-even); Youden (1950), Cancer 3, 32&amp;ndash;35; Fawcett (2006), An introduction to ROC analysis, Pattern Recognition Letters 27, 861&amp;ndash;874.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>TrainMultiscaleAlgorithm</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="235"/>
        <source>Train multi-scale point classifier</source>
        <translation>Multiskalen-Punktklassifikator trainieren</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="47"/>
        <source>Training point cloud (labels in classification)</source>
        <translation>Trainings-Punktwolke (Labels in der Klassifizierung)</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="48"/>
        <source>Further training clouds</source>
        <translation>Weitere Trainings-Punktwolken</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="51"/>
        <source>Training polygons (class from a field)</source>
        <translation>Trainingspolygone (Klasse aus einem Feld)</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="54"/>
        <source>Class field of the polygons</source>
        <translation>Klassenfeld der Polygone</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="58"/>
        <source>Classes to learn (codes, e.g. 2,4,5 or 2=ground,5=palm)</source>
        <translation>Zu lernende Klassen (Codes, z. B. 2,4,5 oder 2=ground,5=palm)</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="61"/>
        <source>Scales: ball diameters (m), list or min:step:max</source>
        <translation>Skalen: Kugeldurchmesser (m), Liste oder min:step:max</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="64"/>
        <source>Maximum training points per class</source>
        <translation>Maximale Trainingspunkte je Klasse</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="67"/>
        <source>Classifier</source>
        <translation>Klassifikator</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="67"/>
        <source>Linear discriminant (CANUPO-like)</source>
        <translation>Lineare Diskriminanzanalyse (wie CANUPO)</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="67"/>
        <source>Linear SVM</source>
        <translation>Lineare SVM</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="67"/>
        <source>Random forest</source>
        <translation>Random Forest</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="71"/>
        <source>Features per scale</source>
        <translation>Merkmale je Skala</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="71"/>
        <source>Eigenvalue proportions and spread (p1, p2, p3, spread)</source>
        <translation>Eigenwertanteile und Streuung (p1, p2, p3, spread)</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="71"/>
        <source>Eigenvalue proportions (p1, p2, p3)</source>
        <translation>Eigenwertanteile (p1, p2, p3)</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="71"/>
        <source>CANUPO barycentric coordinates (a, b)</source>
        <translation>Baryzentrische CANUPO-Koordinaten (a, b)</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="76"/>
        <source>Model file</source>
        <translation>Modelldatei</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="76"/>
        <source>Grove model (*.json)</source>
        <translation>Grove-Modell (*.json)</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="78"/>
        <source>Training report</source>
        <translation>Trainingsbericht</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="78"/>
        <source>HTML (*.html)</source>
        <translation>HTML (*.html)</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="81"/>
        <source>Cross-validated balanced accuracy</source>
        <translation>Kreuzvalidierte balancierte Gesamtgenauigkeit</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="83"/>
        <source>Training samples</source>
        <translation>Trainingsstichproben</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="105"/>
        <source>The model file &apos;{0}&apos; must end in .json. Choose a .json file name.</source>
        <translation>Die Modelldatei '{0}' muss auf .json enden. Wählen Sie einen .json-Dateinamen.</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="108"/>
        <source>The model file must not be one of the training clouds.</source>
        <translation>Die Modelldatei darf keine der Trainings-Punktwolken sein.</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="114"/>
        <source>Learning classes {0} at scales {1} m from {2} cloud(s)</source>
        <translation>Lerne die Klassen {0} auf den Skalen {1} m aus {2} Punktwolke(n)</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="124"/>
        <source>Cross-validated balanced accuracy: {0:.3f}</source>
        <translation>Kreuzvalidierte balancierte Gesamtgenauigkeit: {0:.3f}</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="126"/>
        <source>Class {0}: {1} training points</source>
        <translation>Klasse {0}: {1} Trainingspunkte</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="147"/>
        <source>The training polygons have no field &apos;{0}&apos;. Choose the field that holds the class codes.</source>
        <translation>Die Trainingspolygone haben kein Feld '{0}'. Wählen Sie das Feld, das die Klassencodes enthält.</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="159"/>
        <source>The training cloud has no CRS: the polygons are used as they are, in the cloud&apos;s coordinates.</source>
        <translation>Die Trainings-Punktwolke hat kein KBS: Die Polygone werden unverändert in den Koordinaten der Punktwolke verwendet.</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="171"/>
        <source>The class field &apos;{0}&apos; holds &apos;{1}&apos;, which is not a class code. Use integer LAS classes such as 2, 4 or 5.</source>
        <translation>Das Klassenfeld '{0}' enthält '{1}', was kein Klassencode ist. Verwenden Sie ganzzahlige LAS-Klassen wie 2, 4 oder 5.</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="182"/>
        <source>The training polygons layer has no polygon with a class. Draw polygons and fill in the field &apos;{0}&apos;.</source>
        <translation>Der Layer der Trainingspolygone hat kein Polygon mit einer Klasse. Zeichnen Sie Polygone und füllen Sie das Feld '{0}' aus.</translation>
    </message>
    <message>
        <location filename="../algorithms/train_multiscale.py" line="185"/>
        <source>{0} training polygons</source>
        <translation>{0} Trainingspolygone</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="236"/>
        <source>&lt;p&gt;Learns to tell classes of points apart (for example palms, other vegetation and ground) by how one-, two- or three-dimensional the cloud looks around each point at several scales: the multi-scale dimensionality criterion of CANUPO (Brodu &amp;amp; Lague 2012), used by the palm paper to keep shrubs and broadleaf trees from being counted as palms. The result is a model file for &lt;i&gt;Classify points by multi-scale dimensionality&lt;/i&gt; (grove:classifymultiscale) and &lt;i&gt;Palm inventory&lt;/i&gt;.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Training point cloud&lt;/dt&gt;&lt;dd&gt;A .las/.laz cloud whose classification field holds the training labels. It may be labelled only in part: points of classes not listed below (for example 0 or 1) still form the neighbourhoods but are not learned from, so you can label a few palms, a patch of other vegetation and some ground in a whole flight. Noise (7, 18) and withheld points are ignored.&lt;/dd&gt;&lt;dt&gt;Further training clouds (optional)&lt;/dt&gt;&lt;dd&gt;More labelled clouds, for example hand-segmented palms saved one file each. Their samples are pooled with the first cloud&apos;s.&lt;/dd&gt;&lt;dt&gt;Training polygons (optional)&lt;/dt&gt;&lt;dd&gt;Instead of labelling points, draw polygons over the orthomosaic or the canopy height model (a polygon layer with an integer class field): every point inside a polygon, seen from above, gets the polygon&apos;s class; points outside are context only, and the clouds&apos; own classification is ignored. Draw palm crowns, patches of shrubs or broadleaf crowns and open ground. The layer is reprojected to the CRS of the first training cloud.&lt;/dd&gt;&lt;dt&gt;Class field of the polygons (default &apos;class&apos;)&lt;/dt&gt;&lt;dd&gt;The polygons&apos; integer field with the class code.&lt;/dd&gt;&lt;dt&gt;Classes to learn (default &apos;2,4,5&apos;)&lt;/dt&gt;&lt;dd&gt;Comma-separated class codes, optionally with names: &apos;2=ground,4=other vegetation,5=palm&apos;. Grove uses 2 ground, 3 low vegetation / shrubs, 4 other (broadleaf) vegetation, 5 palm. At least two classes, each with at least 20 labelled points.&lt;/dd&gt;&lt;dt&gt;Scales (m, default &apos;0.25,0.5,0.75,1,1.5,2,3,4,5,6&apos;)&lt;/dt&gt;&lt;dd&gt;Diameters of the balls around each point, as a list or min:step:max ranges (&apos;0.1:0.1:1,1.5:0.5:6&apos;). Cover the size of what separates the classes: from a few point spacings up to a crown diameter. The paper used 43 scales from 0.1 to 6 m; ten scales classify as well (measured) and are four times faster.&lt;/dd&gt;&lt;dt&gt;Maximum training points per class (default 10000)&lt;/dt&gt;&lt;dd&gt;Random training samples per class, over all clouds together. More is slower and rarely better.&lt;/dd&gt;&lt;dt&gt;Classifier (default: random forest)&lt;/dt&gt;&lt;dd&gt;&lt;i&gt;Linear discriminant&lt;/i&gt; is CANUPO&apos;s linear classifier (needs no extra package); &lt;i&gt;linear SVM&lt;/i&gt; is a linear support vector machine; &lt;i&gt;random forest&lt;/i&gt; (scikit-learn needed for training only) separates non-linear class boundaries and was clearly the most accurate on generated plantations (balanced accuracy 0.92 against 0.80-0.83 for the linear ones, four classes, before the smoothing of the classification).&lt;/dd&gt;&lt;dt&gt;Features per scale (advanced, default: proportions and spread)&lt;/dt&gt;&lt;dd&gt;Per scale, from the eigenvalues l1 &amp;gt;= l2 &amp;gt;= l3 of the neighbours&apos; covariance: &lt;i&gt;proportions and spread&lt;/i&gt; p_i = l_i / (l1+l2+l3) and sqrt(l1+l2+l3) / r (how far the points spread in the ball of radius r); &lt;i&gt;proportions&lt;/i&gt; p1, p2, p3 only; or CANUPO&apos;s barycentric coordinates a = p1-p2, b = 2(p2-p3). Measured on generated plantations, the spread adds 1-2 points of accuracy to every classifier, and the random forest does much better with proportions than with a, b (it can split on p3, the scatter, directly).&lt;/dd&gt;&lt;dt&gt;Model file&lt;/dt&gt;&lt;dd&gt;A .json file (with, for a random forest, a .npz of tree arrays of the same name beside it: keep them together). It is plain data, never pickle, so models can be shared safely.&lt;/dd&gt;&lt;dt&gt;Training report (optional)&lt;/dt&gt;&lt;dd&gt;An HTML page with the cross-validated balanced accuracy, the confusion matrix and a plot of how well each scale alone separates the classes.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;p&gt;The model file, the optional report and &lt;b&gt;CV_BALANCED_ACCURACY&lt;/b&gt; (5-fold cross-validated balanced accuracy, 0-1) and &lt;b&gt;N_SAMPLES&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;Reference: Brodu, N. &amp;amp; Lague, D. (2012), 3D terrestrial lidar data classification of complex natural scenes using a multi-scale dimensionality criterion, ISPRS J. Photogramm. Remote Sens. 68, 121-134.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Lernt, Klassen von Punkten (zum Beispiel Palmen, andere Vegetation und Boden) danach zu unterscheiden, wie ein-, zwei- oder dreidimensional die Punktwolke um jeden Punkt auf mehreren Skalen aussieht: das Multiskalen-Dimensionalitätskriterium von CANUPO (Brodu &amp;amp; Lague 2012), mit dem die Palmen-Studie verhindert, dass Sträucher und Laubbäume als Palmen gezählt werden. Das Ergebnis ist eine Modelldatei für &lt;i&gt;Punkte nach Multiskalen-Dimensionalität klassifizieren&lt;/i&gt; (grove:classifymultiscale) und &lt;i&gt;Palmeninventur&lt;/i&gt;.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Trainings-Punktwolke&lt;/dt&gt;&lt;dd&gt;Eine .las/.laz-Punktwolke, deren Klassifizierungsfeld die Trainingslabels enthält. Sie darf nur teilweise gelabelt sein: Punkte von Klassen, die unten nicht aufgeführt sind (zum Beispiel 0 oder 1), bilden weiterhin die Nachbarschaften, es wird aber nicht aus ihnen gelernt; so können Sie in einer ganzen Befliegung einige Palmen, eine Fläche anderer Vegetation und etwas Boden labeln. Rauschen (7, 18) und zurückgehaltene Punkte werden ignoriert.&lt;/dd&gt;&lt;dt&gt;Weitere Trainings-Punktwolken (optional)&lt;/dt&gt;&lt;dd&gt;Weitere gelabelte Punktwolken, zum Beispiel von Hand segmentierte Palmen, jeweils in einer eigenen Datei gespeichert. Ihre Stichproben werden mit denen der ersten Punktwolke zusammengeführt.&lt;/dd&gt;&lt;dt&gt;Trainingspolygone (optional)&lt;/dt&gt;&lt;dd&gt;Statt Punkte zu labeln, zeichnen Sie Polygone über das Orthomosaik oder das Kronenhöhenmodell (ein Polygonlayer mit einem ganzzahligen Klassenfeld): Jeder Punkt, der von oben gesehen innerhalb eines Polygons liegt, erhält die Klasse des Polygons; Punkte außerhalb dienen nur als Kontext, und die eigene Klassifizierung der Punktwolken wird ignoriert. Zeichnen Sie Palmenkronen, Flächen mit Sträuchern oder Laubbaumkronen und offenen Boden. Der Layer wird in das KBS der ersten Trainings-Punktwolke reprojiziert.&lt;/dd&gt;&lt;dt&gt;Klassenfeld der Polygone (Standard 'class')&lt;/dt&gt;&lt;dd&gt;Das ganzzahlige Feld der Polygone mit dem Klassencode.&lt;/dd&gt;&lt;dt&gt;Zu lernende Klassen (Standard '2,4,5')&lt;/dt&gt;&lt;dd&gt;Kommagetrennte Klassencodes, optional mit Namen: '2=ground,4=other vegetation,5=palm'. Grove verwendet 2 Boden, 3 niedrige Vegetation / Sträucher, 4 andere Vegetation (Laubbäume), 5 Palme. Mindestens zwei Klassen mit jeweils mindestens 20 gelabelten Punkten.&lt;/dd&gt;&lt;dt&gt;Skalen (m, Standard '0.25,0.5,0.75,1,1.5,2,3,4,5,6')&lt;/dt&gt;&lt;dd&gt;Durchmesser der Kugeln um jeden Punkt, als Liste oder als Bereiche min:step:max ('0.1:0.1:1,1.5:0.5:6'). Decken Sie die Größe dessen ab, was die Klassen unterscheidet: von einigen Punktabständen bis zu einem Kronendurchmesser. Die Studie verwendete 43 Skalen von 0.1 bis 6 m; zehn Skalen klassifizieren ebenso gut (gemessen) und sind viermal schneller.&lt;/dd&gt;&lt;dt&gt;Maximale Trainingspunkte je Klasse (Standard 10000)&lt;/dt&gt;&lt;dd&gt;Zufällige Trainingsstichproben je Klasse, über alle Punktwolken zusammen. Mehr ist langsamer und selten besser.&lt;/dd&gt;&lt;dt&gt;Klassifikator (Standard: Random Forest)&lt;/dt&gt;&lt;dd&gt;&lt;i&gt;Lineare Diskriminanzanalyse&lt;/i&gt; ist der lineare Klassifikator von CANUPO (benötigt kein zusätzliches Paket); &lt;i&gt;lineare SVM&lt;/i&gt; ist eine lineare Support Vector Machine; &lt;i&gt;Random Forest&lt;/i&gt; (scikit-learn nur für das Training nötig) trennt nichtlineare Klassengrenzen und war auf generierten Plantagen klar am genauesten (balancierte Gesamtgenauigkeit 0.92 gegenüber 0.80-0.83 für die linearen, vier Klassen, vor der Glättung der Klassifizierung).&lt;/dd&gt;&lt;dt&gt;Merkmale je Skala (erweitert, Standard: Anteile und Streuung)&lt;/dt&gt;&lt;dd&gt;Je Skala, aus den Eigenwerten l1 &amp;gt;= l2 &amp;gt;= l3 der Kovarianz der Nachbarn: &lt;i&gt;Anteile und Streuung&lt;/i&gt; p_i = l_i / (l1+l2+l3) und sqrt(l1+l2+l3) / r (wie weit sich die Punkte in der Kugel mit Radius r verteilen); nur &lt;i&gt;Anteile&lt;/i&gt; p1, p2, p3; oder die baryzentrischen Koordinaten von CANUPO a = p1-p2, b = 2(p2-p3). Gemessen auf generierten Plantagen bringt die Streuung jedem Klassifikator 1-2 Prozentpunkte Genauigkeit, und der Random Forest schneidet mit Anteilen deutlich besser ab als mit a, b (er kann direkt nach p3, dem Maß für die räumliche Zerstreuung, aufteilen).&lt;/dd&gt;&lt;dt&gt;Modelldatei&lt;/dt&gt;&lt;dd&gt;Eine .json-Datei (bei einem Random Forest mit einer gleichnamigen .npz-Datei mit Baum-Arrays daneben: Bewahren Sie beide zusammen auf). Sie enthält reine Daten, niemals Pickle, sodass Modelle sicher weitergegeben werden können.&lt;/dd&gt;&lt;dt&gt;Trainingsbericht (optional)&lt;/dt&gt;&lt;dd&gt;Eine HTML-Seite mit der kreuzvalidierten balancierten Gesamtgenauigkeit, der Konfusionsmatrix und einer Grafik, wie gut jede Skala allein die Klassen trennt.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;p&gt;Die Modelldatei, der optionale Bericht sowie &lt;b&gt;CV_BALANCED_ACCURACY&lt;/b&gt; (5-fach kreuzvalidierte balancierte Gesamtgenauigkeit, 0-1) und &lt;b&gt;N_SAMPLES&lt;/b&gt;.&lt;/p&gt;&lt;p&gt;Literatur: Brodu, N. &amp;amp; Lague, D. (2012), 3D terrestrial lidar data classification of complex natural scenes using a multi-scale dimensionality criterion, ISPRS J. Photogramm. Remote Sens. 68, 121-134.&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>VoxelFilterAlgorithm</name>
    <message>
        <location filename="../.build/i18n/strings.py" line="239"/>
        <source>Voxel-grid subsampling</source>
        <translation>Voxelraster-Ausdünnung</translation>
    </message>
    <message>
        <location filename="../algorithms/voxel_filter.py" line="22"/>
        <source>Input point cloud</source>
        <translation>Eingabe-Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/voxel_filter.py" line="23"/>
        <source>Voxel size (m)</source>
        <translation>Voxelgröße (m)</translation>
    </message>
    <message>
        <location filename="../algorithms/voxel_filter.py" line="26"/>
        <source>Subsampled point cloud</source>
        <translation>Ausgedünnte Punktwolke</translation>
    </message>
    <message>
        <location filename="../algorithms/voxel_filter.py" line="27"/>
        <source>Points kept</source>
        <translation>Behaltene Punkte</translation>
    </message>
    <message>
        <location filename="../algorithms/voxel_filter.py" line="34"/>
        <source>The voxel size must be positive (got {0}). Give a size in metres, for example 0.1 (the palm paper&apos;s minimum distance).</source>
        <translation>Die Voxelgröße muss positiv sein (angegeben: {0}). Geben Sie eine Größe in Metern an, zum Beispiel 0.1 (der Mindestabstand der Palmen-Studie).</translation>
    </message>
    <message>
        <location filename="../algorithms/voxel_filter.py" line="40"/>
        <source>Subsampling {0} with {1} m voxels</source>
        <translation>Dünne {0} mit Voxeln von {1} m aus</translation>
    </message>
    <message>
        <location filename="../algorithms/voxel_filter.py" line="42"/>
        <source>Kept {0} of {1} points ({2:.1f} %).</source>
        <translation>{0} von {1} Punkten behalten ({2:.1f} %).</translation>
    </message>
    <message>
        <location filename="../algorithms/voxel_filter.py" line="45"/>
        <source>The cloud was processed in {0} strips to stay within the memory budget.</source>
        <translation>Die Punktwolke wurde in {0} Streifen verarbeitet, um im Speicherbudget zu bleiben.</translation>
    </message>
    <message>
        <location filename="../.build/i18n/strings.py" line="240"/>
        <source>&lt;p&gt;Thins a point cloud to at most one point per cubic voxel. Each occupied voxel keeps exactly one &lt;i&gt;real&lt;/i&gt; point: the one nearest to the centroid of the voxel&apos;s points (never a synthetic average, so every attribute of a kept point is its original value). It evens out the density of photogrammetric clouds, which are much denser on textured surfaces, and makes later steps faster. The palm paper filters with a 0.1 m minimum distance before classifying.&lt;/p&gt;&lt;h3&gt;Parameters&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Input point cloud&lt;/dt&gt;&lt;dd&gt;A .las or .laz file of any size: it is streamed in chunks of a million points, so memory stays bounded (about 1 GiB for the chunks plus about 180 bytes per occupied voxel, within a 2 GiB budget; clouds with more voxels are processed in strips).&lt;/dd&gt;&lt;dt&gt;Voxel size (m, default 0.1)&lt;/dt&gt;&lt;dd&gt;Edge of the cubic voxels, in the units of the CRS. Voxels are aligned to multiples of it in CRS coordinates, so tiles and flights of the same site are thinned on the same grid. Use 0.05-0.1 m before a multi-scale classification, 0.2-0.5 m for quick overviews. It must be positive.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Outputs&lt;/h3&gt;&lt;p&gt;The subsampled point cloud: the kept points in their original order, with every dimension (classification, colour, GPS time, extra bytes...), the header&apos;s point format, scales and offsets, VLRs and the CRS unchanged. &lt;b&gt;KEPT_COUNT&lt;/b&gt; is the number of points written (the number of occupied voxels).&lt;/p&gt;&lt;h3&gt;Details&lt;/h3&gt;&lt;p&gt;When two points are equally near the centroid (for example the two points of a two-point voxel), the one that comes first in the file is kept, so the result is deterministic. A coordinate lying exactly on a voxel boundary belongs to the voxel above it.&lt;/p&gt;&lt;p&gt;Reference: Kattenborn, T., Sperlich, M., Bataua, K. &amp; Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144 (a 0.1 m minimum-distance filter before the classification).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Dünnt eine Punktwolke auf höchstens einen Punkt je würfelförmigem Voxel aus. Jedes belegte Voxel behält genau einen &lt;i&gt;echten&lt;/i&gt; Punkt: den, der dem Schwerpunkt der Punkte des Voxels am nächsten liegt (nie einen synthetischen Mittelwert, sodass jedes Attribut eines behaltenen Punkts sein Originalwert ist). Das gleicht die Dichte photogrammetrischer Punktwolken aus, die auf texturierten Oberflächen viel dichter sind, und beschleunigt spätere Schritte. Die Palmen-Studie filtert vor der Klassifizierung mit einem Mindestabstand von 0.1 m.&lt;/p&gt;&lt;h3&gt;Parameter&lt;/h3&gt;&lt;dl&gt;&lt;dt&gt;Eingabe-Punktwolke&lt;/dt&gt;&lt;dd&gt;Eine .las- oder .laz-Datei beliebiger Größe: Sie wird in Blöcken von einer Million Punkten gestreamt, sodass der Speicherbedarf begrenzt bleibt (etwa 1 GiB für die Blöcke plus etwa 180 Bytes je belegtem Voxel, innerhalb eines Budgets von 2 GiB; Punktwolken mit mehr Voxeln werden in Streifen verarbeitet).&lt;/dd&gt;&lt;dt&gt;Voxelgröße (m, Standard 0.1)&lt;/dt&gt;&lt;dd&gt;Kantenlänge der würfelförmigen Voxel, in den Einheiten des KBS. Die Voxel werden an Vielfachen davon in KBS-Koordinaten ausgerichtet, sodass Kacheln und Befliegungen desselben Gebiets auf demselben Raster ausgedünnt werden. Verwenden Sie 0.05-0.1 m vor einer Multiskalen-Klassifizierung, 0.2-0.5 m für schnelle Übersichten. Sie muss positiv sein.&lt;/dd&gt;&lt;/dl&gt;&lt;h3&gt;Ausgaben&lt;/h3&gt;&lt;p&gt;Die ausgedünnte Punktwolke: die behaltenen Punkte in ihrer ursprünglichen Reihenfolge, mit allen Dimensionen (Klassifizierung, Farbe, GPS-Zeit, Extra Bytes...), dem Punktformat des Headers, Skalierungen und Offsets, VLRs und dem KBS unverändert. &lt;b&gt;KEPT_COUNT&lt;/b&gt; ist die Anzahl der geschriebenen Punkte (die Anzahl der belegten Voxel).&lt;/p&gt;&lt;h3&gt;Details&lt;/h3&gt;&lt;p&gt;Wenn zwei Punkte gleich nah am Schwerpunkt liegen (zum Beispiel die beiden Punkte eines Voxels mit zwei Punkten), wird derjenige behalten, der in der Datei zuerst kommt, sodass das Ergebnis deterministisch ist. Eine Koordinate, die genau auf einer Voxelgrenze liegt, gehört zum darüberliegenden Voxel.&lt;/p&gt;&lt;p&gt;Literatur: Kattenborn, T., Sperlich, M., Bataua, K. &amp; Koch, B. (2014), Automatic single palm tree detection in plantations using UAV-based photogrammetric point clouds, ISPRS Archives XL-3, 139-144 (ein Mindestabstandsfilter von 0.1 m vor der Klassifizierung).&lt;/p&gt;</translation>
    </message>
</context>
</TS>
