<?xml version="1.0"?>
<LandXML xmlns="http://www.landxml.org/schema/LandXML-1.2" version="1.2">
<Units><Metric linearUnit="meter"/></Units>
<Alignments>
<Alignment name="A" staStart="0" length="1000">
<Profile name="P1"><ProfAlign name="FG"><PVI>0 100</PVI><PVI>1000 110</PVI></ProfAlign></Profile>
<Profile name="P2"><ProfAlign name="FG"><PVI>0 100</PVI><PVI>1000 190</PVI></ProfAlign></Profile>
</Alignment>
<Alignment name="B" staStart="0" length="1000">
<Profile name="P"><ProfAlign name="FG"><PVI>0 100</PVI><ParaCurve>500 130</ParaCurve><PVI>1000 100</PVI></ProfAlign></Profile>
</Alignment>
</Alignments></LandXML>
