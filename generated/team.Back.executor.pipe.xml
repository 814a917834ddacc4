<?xml version="1.0" encoding="UTF-8"?>
<pnml>
<net id="Defence.Back.executor" type="P/T net">
<token id="Default" enabled="true" red="0" green="0" blue="0"/>
<place id="action.Back.PassBackToKeeper">
 <graphics><position x="3105.0" y="60.0"/></graphics>
 <name><value>action.Back.PassBackToKeeper</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefPassing">
 <graphics><position x="221.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Back.DefPassing</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefHasBall">
 <graphics><position x="1306.0" y="280.0"/></graphics>
 <name><value>predicate.Back.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefPassing">
 <graphics><position x="68.0" y="280.0"/></graphics>
 <name><value>predicate.Back.DefPassing</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefHasBall">
 <graphics><position x="1459.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Back.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.ClearBallUpfield">
 <graphics><position x="3349.0" y="60.0"/></graphics>
 <name><value>action.Back.ClearBallUpfield</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInOffGoal">
 <graphics><position x="805.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInGoal">
 <graphics><position x="402.0" y="280.0"/></graphics>
 <name><value>predicate.BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInOffGoal">
 <graphics><position x="666.0" y="280.0"/></graphics>
 <name><value>predicate.BallInOffGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInGoal">
 <graphics><position x="520.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInCloseGoal">
 <graphics><position x="972.0" y="280.0"/></graphics>
 <name><value>predicate.BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInCloseGoal">
 <graphics><position x="1125.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="BallInPenaltyArea">
 <graphics><position x="1960.0" y="280.0"/></graphics>
 <name><value>predicate.BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallInPenaltyArea">
 <graphics><position x="2127.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.LetBallGo">
 <graphics><position x="3593.0" y="60.0"/></graphics>
 <name><value>action.Back.LetBallGo</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefNoBall">
 <graphics><position x="1786.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Back.DefNoBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefNoBall">
 <graphics><position x="1640.0" y="280.0"/></graphics>
 <name><value>predicate.Back.DefNoBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.GetOpen">
 <graphics><position x="600.0" y="398.0"/></graphics>
 <name><value>action.Back.GetOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefOpen">
 <graphics><position x="360.0" y="618.0"/></graphics>
 <name><value>predicate.NOT_Back.DefOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefOpen">
 <graphics><position x="228.0" y="618.0"/></graphics>
 <name><value>predicate.Back.DefOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Keeper.GKHasBall">
 <graphics><position x="68.0" y="618.0"/></graphics>
 <name><value>predicate.Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.MarkAttacker">
 <graphics><position x="4018.0" y="60.0"/></graphics>
 <name><value>action.Back.MarkAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Back.DefMarking">
 <graphics><position x="2844.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Back.DefMarking</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="Back.DefMarking">
 <graphics><position x="2691.0" y="280.0"/></graphics>
 <name><value>predicate.Back.DefMarking</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.TackleAttacker">
 <graphics><position x="3788.0" y="60.0"/></graphics>
 <name><value>action.Back.TackleAttacker</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_BallMoving2Goal">
 <graphics><position x="2322.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_BallMoving2Goal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="NOT_Keeper.GKHasBall">
 <graphics><position x="2503.0" y="280.0"/></graphics>
 <name><value>predicate.NOT_Keeper.GKHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,1</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<place id="action.Back.HoldZone">
 <graphics><position x="781.0" y="398.0"/></graphics>
 <name><value>action.Back.HoldZone</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <initialMarking><value>Default,0</value><graphics><offset x="0.0" y="0.0"/></graphics></initialMarking>
 <capacity><value>0</value></capacity>
</place>
<transition id="Back.PassBackToKeeper.DefPassing">
 <graphics><position x="68.0" y="170.0"/></graphics>
 <name><value>Back.PassBackToKeeper.DefPassing</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>2.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal">
 <graphics><position x="340.0" y="170.0"/></graphics>
 <name><value>Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal">
 <graphics><position x="745.0" y="170.0"/></graphics>
 <name><value>Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea">
 <graphics><position x="1185.0" y="170.0"/></graphics>
 <name><value>Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.8</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.LetBallGo.DefNoBall">
 <graphics><position x="1639.0" y="170.0"/></graphics>
 <name><value>Back.LetBallGo.DefNoBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>4.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.GetOpen.DefOpen">
 <graphics><position x="108.0" y="508.0"/></graphics>
 <name><value>Back.GetOpen.DefOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>1.0</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.MarkAttacker.DefMarking">
 <graphics><position x="2113.0" y="170.0"/></graphics>
 <name><value>Back.MarkAttacker.DefMarking</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.7</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.TackleAttacker.DefHasBall">
 <graphics><position x="1855.0" y="170.0"/></graphics>
 <name><value>Back.TackleAttacker.DefHasBall</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.4</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<transition id="Back.HoldZone.DefOpen">
 <graphics><position x="296.0" y="508.0"/></graphics>
 <name><value>Back.HoldZone.DefOpen</value><graphics><offset x="32.0" y="8.0"/></graphics></name>
 <orientation><value>0</value></orientation>
 <rate><value>0.2</value></rate>
 <timed><value>true</value></timed>
 <infiniteServer><value>false</value></infiniteServer>
 <priority><value>1</value></priority>
</transition>
<arc id="action.Back.PassBackToKeeper to Back.PassBackToKeeper.DefPassing" source="action.Back.PassBackToKeeper" target="Back.PassBackToKeeper.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3120.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3120.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefPassing to Back.PassBackToKeeper.DefPassing" source="NOT_Back.DefPassing" target="Back.PassBackToKeeper.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="236.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="236.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="80.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.PassBackToKeeper.DefPassing" source="Back.DefHasBall" target="Back.PassBackToKeeper.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1321.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1309.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="86.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.PassBackToKeeper.DefPassing to action.Back.PassBackToKeeper" source="Back.PassBackToKeeper.DefPassing" target="action.Back.PassBackToKeeper"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3120.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3120.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.PassBackToKeeper.DefPassing to Back.DefPassing" source="Back.PassBackToKeeper.DefPassing" target="Back.DefPassing"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="74.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.PassBackToKeeper.DefPassing to NOT_Back.DefHasBall" source="Back.PassBackToKeeper.DefPassing" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="92.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1468.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1474.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Back.ClearBallUpfield to Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" source="action.Back.ClearBallUpfield" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3364.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3358.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="355.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="355.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" source="Back.DefHasBall" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1321.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1313.8" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="367.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="355.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" source="NOT_BallInOffGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="820.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="814.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="361.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="355.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" source="BallInGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="417.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="417.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="343.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="355.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal to action.Back.ClearBallUpfield" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="355.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="355.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3358.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3364.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal to Back.DefHasBall" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="355.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="367.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1313.8" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1321.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal to BallInOffGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="355.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="355.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="675.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="681.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal to NOT_BallInGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInGoal" target="NOT_BallInGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="355.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="349.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="535.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="535.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Back.ClearBallUpfield to Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" source="action.Back.ClearBallUpfield" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3364.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3364.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="760.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="760.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" source="Back.DefHasBall" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1321.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1318.6" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="772.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="760.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" source="NOT_BallInOffGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="820.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="820.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="754.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="760.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInCloseGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" source="BallInCloseGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="987.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="987.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="760.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="760.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal to action.Back.ClearBallUpfield" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="760.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="760.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3364.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3364.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal to Back.DefHasBall" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="760.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="772.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1318.6" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1321.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal to BallInOffGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="760.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="748.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="681.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="681.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal to NOT_BallInCloseGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInCloseGoal" target="NOT_BallInCloseGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="760.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="766.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1140.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1140.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Back.ClearBallUpfield to Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" source="action.Back.ClearBallUpfield" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3364.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3370.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1200.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1200.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" source="Back.DefHasBall" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1321.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1323.4" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1200.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1200.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallInOffGoal to Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" source="NOT_BallInOffGoal" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="820.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="826.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1194.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1200.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" source="BallInPenaltyArea" target="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1975.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1969.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1206.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1200.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea to action.Back.ClearBallUpfield" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" target="action.Back.ClearBallUpfield"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1200.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1200.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3370.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3364.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea to Back.DefHasBall" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1200.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1200.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1323.4" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1321.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea to BallInOffGoal" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" target="BallInOffGoal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1200.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1188.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="687.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="681.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea to NOT_BallInPenaltyArea" source="Back.ClearBallUpfield.BallInOffGoal.from_BallInPenaltyArea" target="NOT_BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1200.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1212.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2142.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2142.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Back.LetBallGo to Back.LetBallGo.DefNoBall" source="action.Back.LetBallGo" target="Back.LetBallGo.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3608.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3608.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1654.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1654.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefNoBall to Back.LetBallGo.DefNoBall" source="NOT_Back.DefNoBall" target="Back.LetBallGo.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1801.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1798.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1663.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1654.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefHasBall to Back.LetBallGo.DefNoBall" source="Back.DefHasBall" target="Back.LetBallGo.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1321.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1328.2" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1645.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1654.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.LetBallGo.DefNoBall to action.Back.LetBallGo" source="Back.LetBallGo.DefNoBall" target="action.Back.LetBallGo"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1654.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1654.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3608.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3608.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.LetBallGo.DefNoBall to Back.DefNoBall" source="Back.LetBallGo.DefNoBall" target="Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1654.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1657.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1652.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1655.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.LetBallGo.DefNoBall to NOT_Back.DefHasBall" source="Back.LetBallGo.DefNoBall" target="NOT_Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1654.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1651.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1474.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1474.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Back.GetOpen to Back.GetOpen.DefOpen" source="action.Back.GetOpen" target="Back.GetOpen.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="615.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="615.0" y="444.0" curvePoint="false"/>
 <arcpath id="002" x="123.0" y="500.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="Keeper.GKHasBall to Back.GetOpen.DefOpen" source="Keeper.GKHasBall" target="Back.GetOpen.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="83.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="83.0" y="610.0" curvePoint="false"/>
 <arcpath id="002" x="117.0" y="554.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefOpen to Back.GetOpen.DefOpen" source="NOT_Back.DefOpen" target="Back.GetOpen.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="375.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="372.0" y="610.0" curvePoint="false"/>
 <arcpath id="002" x="129.0" y="554.0" curvePoint="false"/>
 <arcpath id="003" x="123.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="Back.GetOpen.DefOpen to action.Back.GetOpen" source="Back.GetOpen.DefOpen" target="action.Back.GetOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="500.0" curvePoint="false"/>
 <arcpath id="002" x="615.0" y="444.0" curvePoint="false"/>
 <arcpath id="003" x="615.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="Back.GetOpen.DefOpen to Keeper.GKHasBall" source="Back.GetOpen.DefOpen" target="Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="117.0" y="554.0" curvePoint="false"/>
 <arcpath id="002" x="83.0" y="610.0" curvePoint="false"/>
 <arcpath id="003" x="83.0" y="633.0" curvePoint="false"/>
</arc>
<arc id="Back.GetOpen.DefOpen to Back.DefOpen" source="Back.GetOpen.DefOpen" target="Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="123.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="123.0" y="554.0" curvePoint="false"/>
 <arcpath id="002" x="240.0" y="610.0" curvePoint="false"/>
 <arcpath id="003" x="243.0" y="633.0" curvePoint="false"/>
</arc>
<arc id="action.Back.MarkAttacker to Back.MarkAttacker.DefMarking" source="action.Back.MarkAttacker" target="Back.MarkAttacker.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="4033.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="4033.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="2128.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="2128.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Back.MarkAttacker.DefMarking" source="BallInPenaltyArea" target="Back.MarkAttacker.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1975.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1981.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2122.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2128.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefMarking to Back.MarkAttacker.DefMarking" source="NOT_Back.DefMarking" target="Back.MarkAttacker.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2859.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2859.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="2134.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="2128.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.MarkAttacker.DefMarking to action.Back.MarkAttacker" source="Back.MarkAttacker.DefMarking" target="action.Back.MarkAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2128.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2128.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="4033.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="4033.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.MarkAttacker.DefMarking to BallInPenaltyArea" source="Back.MarkAttacker.DefMarking" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2128.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2122.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1981.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1975.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.MarkAttacker.DefMarking to Back.DefMarking" source="Back.MarkAttacker.DefMarking" target="Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2128.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="2128.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2709.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2706.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Back.TackleAttacker to Back.TackleAttacker.DefHasBall" source="action.Back.TackleAttacker" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="3803.0" y="75.0" curvePoint="false"/>
 <arcpath id="001" x="3803.0" y="106.0" curvePoint="false"/>
 <arcpath id="002" x="1870.0" y="162.0" curvePoint="false"/>
 <arcpath id="003" x="1870.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefMarking to Back.TackleAttacker.DefHasBall" source="Back.DefMarking" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2706.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2703.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1882.0" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1870.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="BallInPenaltyArea to Back.TackleAttacker.DefHasBall" source="BallInPenaltyArea" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1975.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1975.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1871.7142857142858" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1870.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_BallMoving2Goal to Back.TackleAttacker.DefHasBall" source="NOT_BallMoving2Goal" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2337.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2337.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1875.142857142857" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1870.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Keeper.GKHasBall to Back.TackleAttacker.DefHasBall" source="NOT_Keeper.GKHasBall" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="2518.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="2518.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1878.5714285714287" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1870.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefHasBall to Back.TackleAttacker.DefHasBall" source="NOT_Back.DefHasBall" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1474.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1480.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1861.4285714285713" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1870.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.DefNoBall to Back.TackleAttacker.DefHasBall" source="Back.DefNoBall" target="Back.TackleAttacker.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1655.0" y="295.0" curvePoint="false"/>
 <arcpath id="001" x="1658.0" y="272.0" curvePoint="false"/>
 <arcpath id="002" x="1864.857142857143" y="216.0" curvePoint="false"/>
 <arcpath id="003" x="1870.0" y="185.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to action.Back.TackleAttacker" source="Back.TackleAttacker.DefHasBall" target="action.Back.TackleAttacker"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1870.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1870.0" y="162.0" curvePoint="false"/>
 <arcpath id="002" x="3803.0" y="106.0" curvePoint="false"/>
 <arcpath id="003" x="3803.0" y="75.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to Back.DefMarking" source="Back.TackleAttacker.DefHasBall" target="Back.DefMarking"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1870.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1882.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2703.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2706.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to BallInPenaltyArea" source="Back.TackleAttacker.DefHasBall" target="BallInPenaltyArea"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1870.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1871.7142857142858" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1975.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1975.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to NOT_BallMoving2Goal" source="Back.TackleAttacker.DefHasBall" target="NOT_BallMoving2Goal"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1870.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1875.142857142857" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2337.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2337.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to NOT_Keeper.GKHasBall" source="Back.TackleAttacker.DefHasBall" target="NOT_Keeper.GKHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1870.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1878.5714285714287" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="2518.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="2518.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to Back.DefHasBall" source="Back.TackleAttacker.DefHasBall" target="Back.DefHasBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1870.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1858.0" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1333.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1321.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="Back.TackleAttacker.DefHasBall to NOT_Back.DefNoBall" source="Back.TackleAttacker.DefHasBall" target="NOT_Back.DefNoBall"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="1870.0" y="185.0" curvePoint="false"/>
 <arcpath id="001" x="1868.2857142857142" y="216.0" curvePoint="false"/>
 <arcpath id="002" x="1804.0" y="272.0" curvePoint="false"/>
 <arcpath id="003" x="1801.0" y="295.0" curvePoint="false"/>
</arc>
<arc id="action.Back.HoldZone to Back.HoldZone.DefOpen" source="action.Back.HoldZone" target="Back.HoldZone.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="796.0" y="413.0" curvePoint="false"/>
 <arcpath id="001" x="796.0" y="444.0" curvePoint="false"/>
 <arcpath id="002" x="311.0" y="500.0" curvePoint="false"/>
 <arcpath id="003" x="311.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="NOT_Back.DefOpen to Back.HoldZone.DefOpen" source="NOT_Back.DefOpen" target="Back.HoldZone.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="375.0" y="633.0" curvePoint="false"/>
 <arcpath id="001" x="378.0" y="610.0" curvePoint="false"/>
 <arcpath id="002" x="314.0" y="554.0" curvePoint="false"/>
 <arcpath id="003" x="311.0" y="523.0" curvePoint="false"/>
</arc>
<arc id="Back.HoldZone.DefOpen to action.Back.HoldZone" source="Back.HoldZone.DefOpen" target="action.Back.HoldZone"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="311.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="311.0" y="500.0" curvePoint="false"/>
 <arcpath id="002" x="796.0" y="444.0" curvePoint="false"/>
 <arcpath id="003" x="796.0" y="413.0" curvePoint="false"/>
</arc>
<arc id="Back.HoldZone.DefOpen to Back.DefOpen" source="Back.HoldZone.DefOpen" target="Back.DefOpen"><inscription><value>Default,1</value></inscription><type value="normal"/>
 <arcpath id="000" x="311.0" y="523.0" curvePoint="false"/>
 <arcpath id="001" x="308.0" y="554.0" curvePoint="false"/>
 <arcpath id="002" x="246.0" y="610.0" curvePoint="false"/>
 <arcpath id="003" x="243.0" y="633.0" curvePoint="false"/>
</arc>
</net>
</pnml>
