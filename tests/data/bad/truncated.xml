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
          <PntList2D>0 1198.2 200 1210.5 400 1221.0 700 1245.3 950 1268.0 1250 1262.1 1600 1300.9 2000 1