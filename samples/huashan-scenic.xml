<?xml version="1.0" encoding="UTF-8"?>
<!-- aligncheck sample: a scenic-spot mountain road served by electric buses (invented data,
     round numbers so that every finding can be checked by hand; see samples/README.md). -->
<LandXML xmlns="http://www.landxml.org/schema/LandXML-1.2" version="1.2" date="2026-12-12" time="09:00:00">
  <Units>
    <Metric linearUnit="meter" areaUnit="squareMeter" volumeUnit="cubicMeter" angularUnit="decimal degrees" directionUnit="decimal degrees"/>
  </Units>
  <Project name="Huashan scenic road (sample)"/>
  <Application name="aligncheck sample" version="0.1.0"/>
  <Alignments name="Scenic roads">
    <Alignment name="Scenic-A" staStart="0" length="2800">
      <CoordGeom>
        <Line length="2800"><Start>500000 3800000</Start><End>502800 3800000</End></Line>
      </CoordGeom>
      <Profile name="Scenic-A">
        <ProfSurf name="Existing ground">
          <PntList2D>0 1198.2 200 1210.5 400 1221.0 700 1245.3 950 1268.0 1250 1262.1 1600 1300.9 2000 1311.0 2300 1290.2 2800 1270.4</PntList2D>
        </ProfSurf>
        <ProfAlign name="Design">
          <PVI>0 1200.000</PVI>
          <ParaCurve length="80">400 1224.000</ParaCurve>
          <ParaCurve length="100">950 1270.750</ParaCurve>
          <ParaCurve length="120">1250 1264.750</ParaCurve>
          <ParaCurve length="120">1600 1301.500</ParaCurve>
          <ParaCurve length="100">2000 1313.500</ParaCurve>
          <ParaCurve length="80">2300 1291.000</ParaCurve>
          <PVI>2800 1271.000</PVI>
        </ProfAlign>
      </Profile>
      <Feature name="SpeedStation" code="0" source="aligncheck sample">
        <Property label="station" value="0"/>
        <Property label="speed" value="40"/>
      </Feature>
    </Alignment>
    <Alignment name="Ground survey only" staStart="0" length="500">
      <Profile name="Survey">
        <ProfSurf name="Survey ground"><PntList2D>0 1200 500 1230</PntList2D></ProfSurf>
      </Profile>
    </Alignment>
  </Alignments>
</LandXML>
