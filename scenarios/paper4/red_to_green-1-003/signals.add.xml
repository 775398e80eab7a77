<additional>
    <tlLogic id="A0" type="static" programID="paper4" offset="0">
        <phase duration="24" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="3" state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="40" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="3" state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
</additional>
