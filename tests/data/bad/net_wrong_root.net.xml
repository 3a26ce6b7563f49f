<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vehicle id="v" depart="0"/>
</routes>
