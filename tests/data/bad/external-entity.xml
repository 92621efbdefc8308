<?xml version="1.0"?>
<!DOCTYPE LandXML [<!ENTITY xxe SYSTEM "file:///etc/passwd">]>
<LandXML><Alignments><Alignment name="&xxe;"><Profile><ProfAlign><PVI>0 1</PVI><PVI>100 2</PVI></ProfAlign></Profile></Alignment></Alignments></LandXML>
