<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vehicle id="v0" depart="0.00"/>
</routes>
