<?xml version="1.0"?>
<LandXML xmlns="http://www.landxml.org/schema/LandXML-1.2" version="1.2"><Units><Metric linearUnit="meter"/></Units><Alignments><Alignment name="=HYPERLINK(&quot;http://x.invalid&quot;,&quot;click&quot;)" staStart="0" length="1000"><Profile><ProfAlign name="FG"><PVI>0 100</PVI><PVI>300 127</PVI></ProfAlign></Profile></Alignment></Alignments></LandXML>
