<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20">
    <location netOffset="0.00,1e309" convBoundary="0.00,0.00,100.00,10.00" origBoundary="0,0,100,10" projParameter="!"/>
</net>
