<?xml version="1.0" encoding="UTF-8"?>
<tileset version="1.8" tiledversion="1.8.2" name="deixis" tilewidth="32" tileheight="32" tilecount="19" columns="8">
 <image source="deixis.png" width="256" height="96"/>
 <tile id="0" type="floor"/>
 <tile id="1" type="wall"/>
 <tile id="2" type="door"/>
 <tile id="3" type="exit"/>
 <tile id="4" type="hero"/>
 <tile id="5" type="key"/>
 <tile id="6" type="treasure"/>
 <tile id="7" type="food"/>
 <tile id="8" type="potion"/>
 <tile id="9" type="block"/>
 <tile id="10" type="egg"/>
 <tile id="11" type="grunt"/>
 <tile id="12" type="ghost"/>
 <tile id="13" type="thief"/>
 <tile id="14" type="snobee"/>
 <tile id="15" type="generator.grunt"/>
 <tile id="16" type="generator.ghost"/>
 <tile id="17" type="generator.thief"/>
 <tile id="18" type="generator.snobee"/>
</tileset>
