<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE net [
  <!ENTITY lol "lollollollollollollollollollol">
  <!ENTITY secret SYSTEM "file:///etc/hostname">
]>
<net version="1.20">
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,100.00,0.00" origBoundary="0.00,0.00,100.00,0.00" projParameter="!"/>
    <edge id="e" from="a" to="b" priority="1">
        <lane id="&secret;&lol;" index="0" speed="13.89" length="100.00" shape="0.00,-1.60 100.00,-1.60"/>
    </edge>
</net>
